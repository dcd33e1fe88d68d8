// SPDX-License-Identifier: GPL-3.0-or-later
// Red curves (docs/design.md 7.3): the passage sequences docs/design.md lists on the corpus, and
// criterion (b) naming an unbalanced region when completion fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "completion/red_curves.hpp"
#include "smoothsketch/completion.hpp"
#include "smoothsketch/error.hpp"
#include "test_prepare.hpp"

namespace smoothsketch {
namespace {

PreparedSketch corpus(const std::string& rel) {
  return prepare_sketch(read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel));
}

// A cyclic sequence in its smallest rotation (passages are two letters each).
std::string rotated_min(const std::string& q) {
  std::string best = q;
  for (size_t i = 2; i < q.size(); i += 2) best = std::min(best, q.substr(i) + q.substr(0, i));
  return best;
}

// The sequences of walks that pass any endpoint, each in its smallest rotation.
std::vector<std::string> sequences(const PreparedSketch& s) {
  std::vector<std::string> out;
  for (const auto& c : completion::red_curves(s))
    if (const std::string q = completion::passage_sequence(c); !q.empty())
      out.push_back(rotated_min(q));
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RedCurves, TheDesignNotesSequences) {
  EXPECT_EQ(sequences(corpus("sketches/bean.json")), std::vector<std::string>{rotated_min("StEc")});
  EXPECT_EQ(sequences(corpus("sketches/snake.json")),
            std::vector<std::string>{rotated_min("StEtStEt")});
  EXPECT_EQ(sequences(corpus("sketches/leg_front.json")),
            std::vector<std::string>{rotated_min("ScEtStEc")});
}

TEST(RedCurves, ClosedDrawingsPassNothing) {
  for (const auto& c : completion::red_curves(corpus("sketches/torus_front.json")))
    EXPECT_TRUE(c.passages.empty());
}

TEST(RedCurves, CriterionBNamesAnUnbalancedRegion) {
  // Built by hand (the sketch stage would refuse the stem's side): a circle and, inside it, a
  // stem from a free cusp to a T on the circle. The disc's red curve goes round the cusp (a
  // start) and turns at the T's stem (no passage): one start, no end.
  PreparedSketch s;
  Stroke circle;
  for (int i = 0; i < 120; ++i)
    circle.points.push_back({0.9 * std::cos(i * 2 * 3.14159265358979 / 120),
                             0.9 * std::sin(i * 2 * 3.14159265358979 / 120)});
  circle.closed = true;
  Stroke stem;
  for (int i = 0; i <= 20; ++i) stem.points.push_back({0.9 * i / 20.0, 0.0});
  s.strokes = {circle, stem};
  Endpoint cusp{1, true, EndpointKind::Cusp, {0, 0}, {1, 0}};
  Endpoint tee{1, false, EndpointKind::TJunction, {0.9, 0}, {1, 0}, 0, 0};
  s.endpoints = {cusp, tee};
  std::vector<std::string> seqs;
  for (const auto& c : completion::red_curves(s)) seqs.push_back(completion::passage_sequence(c));
  EXPECT_NE(std::find(seqs.begin(), seqs.end(), "Sc"), seqs.end());
  const completion::OuterRegion outer(s);
  const auto ex = completion::explain_unbalanced_region(s, outer);
  ASSERT_TRUE(ex.has_value());
  EXPECT_EQ(ex->stroke, 1);
  EXPECT_NE(ex->message.find("passes 1 stroke start and 0 stroke ends"), std::string::npos)
      << ex->message;
}

TEST(RedCurves, BalancedCorpusDrawingsHaveNoExplanation) {
  for (const char* f : {"sketches/bean.json", "sketches/snake.json", "sketches/leg_front.json",
                        "sketches/torus_swallowtail.json"}) {
    const PreparedSketch s = corpus(f);
    EXPECT_FALSE(completion::explain_unbalanced_region(s, completion::OuterRegion(s)).has_value())
        << f;
  }
}

}  // namespace
}  // namespace smoothsketch
