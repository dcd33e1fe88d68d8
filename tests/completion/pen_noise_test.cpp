// SPDX-License-Identifier: GPL-3.0-or-later
// A drawing made with a mouse (light noise, then rounded to whole pixels) has the same stroke
// ends as the clean drawing: the same kinds, tangents within a few degrees, and the same
// default completion. The tangents feed the figural-completion energy and the hidden cusps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "smoothsketch/completion.hpp"

namespace smoothsketch {
namespace {

Sketch load(const std::string& rel) {
  return read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel);
}

Sketch mouse_copy(Sketch s, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.3);  // pixels
  for (Stroke& k : s.strokes) {
    Stroke out = k;
    out.points.clear();
    for (Vec2 p : k.points) {
      const Vec2 q{std::round(p.x + noise(rng)), std::round(p.y + noise(rng))};
      if (out.points.empty() || !(out.points.back() == q)) out.points.push_back(q);
    }
    k = out;
  }
  return s;
}

double degrees_between(Vec2 a, Vec2 b) {
  const double c = dot(a, b) / (norm(a) * norm(b));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

struct Case {
  const char* file;
  int genus, components;
};

class PenNoise : public ::testing::TestWithParam<Case> {};

// Up to this many degrees from the clean drawing's tangent at every end, over the copies: the
// chord over 2 x tol gives at most 4.7; over a quarter tol (about one sample) 5-11.
constexpr double kMaxTangentChange = 6.0;

TEST_P(PenNoise, MouseCopiesKeepEndTangentsAndTopology) {
  const PreparedSketch clean = prepare_sketch(load(GetParam().file));
  ASSERT_FALSE(clean.endpoints.empty());
  double worst = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const PreparedSketch noisy = prepare_sketch(mouse_copy(load(GetParam().file), seed));
    ASSERT_EQ(noisy.endpoints.size(), clean.endpoints.size()) << "seed " << seed;
    for (const Endpoint& e : clean.endpoints) {
      const Endpoint* match = nullptr;
      for (const Endpoint& f : noisy.endpoints)
        if (f.kind == e.kind && f.is_start == e.is_start &&
            (!match || norm(f.position - e.position) < norm(match->position - e.position)))
          match = &f;
      ASSERT_NE(match, nullptr) << "seed " << seed;
      worst = std::max(worst, degrees_between(e.tangent, match->tangent));
    }
    const Completion c = complete_drawing(noisy);
    ASSERT_FALSE(c.alternatives.empty()) << "seed " << seed;
    EXPECT_EQ(c.alternatives[0].genus, GetParam().genus) << "seed " << seed;
    EXPECT_EQ(c.alternatives[0].components, GetParam().components) << "seed " << seed;
  }
  EXPECT_LE(worst, kMaxTangentChange);
  RecordProperty("worst_tangent_change_deg", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(Drawings, PenNoise,
                         ::testing::Values(Case{"sketches/bean.json", 0, 1},
                                           Case{"real/head_01.json", 0, 1},
                                           Case{"real/genus2_05.json", 2, 1},
                                           Case{"real/legged_05.json", 0, 1}));

}  // namespace
}  // namespace smoothsketch
