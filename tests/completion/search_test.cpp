// SPDX-License-Identifier: GPL-3.0-or-later
// The configuration search on drawings with 2, 4, 8 and 20 endpoints: chains of circles, each
// partly behind its neighbour. Every hidden path must close its own circle (the nearest S is
// sometimes the neighbour's), each circle is one sphere.
#include <gtest/gtest.h>

#include "drawings.hpp"
#include "smoothsketch/completion.hpp"

namespace smoothsketch {
namespace {

class ChainSearch : public ::testing::TestWithParam<int> {};

TEST_P(ChainSearch, ClosesEveryCircleBehindItsNeighbour) {
  const int endpoints = GetParam();
  const int circles = endpoints / 2 + 1;
  const int rows = endpoints >= 20 ? 2 : 1;
  const int per_row = (circles + rows - 1) / rows;
  auto strokes = testing::chains(rows, rows == 1 ? circles : per_row,
                                 rows == 1 ? 1.6 / (1.5 * circles + 0.5) : 0.14, 0.01);
  const PreparedSketch ps = testing::prepare_world(strokes);
  ASSERT_EQ(static_cast<int>(ps.endpoints.size()),
            rows == 1 ? endpoints : 2 * rows * (per_row - 1));
  const Completion c = complete_drawing(ps);
  ASSERT_FALSE(c.alternatives.empty());
  const auto& best = c.alternatives[0];
  const int n_circles = static_cast<int>(ps.strokes.size());
  EXPECT_EQ(best.components, n_circles);
  EXPECT_EQ(best.genus, 0);
  EXPECT_EQ(best.euler_characteristic, 2 * n_circles);
  for (const auto& p : best.paths) {
    EXPECT_EQ(ps.endpoints[p.from_endpoint].stroke, ps.endpoints[p.to_endpoint].stroke);
    EXPECT_EQ(p.kind, PathKind::Arc);
  }
  // Each hidden arc lies under its occluder: label 2 everywhere it is hidden.
  for (const auto& curve : best.labeled.curves)
    for (size_t i = 0; i < curve.points.size(); ++i)
      EXPECT_EQ(curve.label[i], curve.visible[i] ? 0 : 2);
}

INSTANTIATE_TEST_SUITE_P(Sizes, ChainSearch, ::testing::Values(2, 4, 8, 20));

TEST(Search, KeepsRankedAlternativesBestFirst) {
  const PreparedSketch ps = testing::prepare_world(testing::circle_chain(2, {-0.4, 0}, 0.5, 0.01));
  const Completion c = complete_drawing(ps);
  ASSERT_GE(c.alternatives.size(), 2u);
  for (size_t k = 1; k < c.alternatives.size(); ++k)
    EXPECT_LE(c.alternatives[k - 1].score, c.alternatives[k].score);
  // The default keeps the blobs apart; the alternative joins them through two hidden cusps.
  EXPECT_EQ(c.alternatives[0].components, 2);
  EXPECT_EQ(c.alternatives[1].components, 1);
  EXPECT_EQ(c.alternatives[1].paths[0].kind, PathKind::TwoCuspsU);
  EXPECT_EQ(c.alternatives[1].paths[0].hidden_cusps.size(), 2u);
  // The score adds the one-body prior per extra component (and the cusp prior, 0 by default).
  const CompletionOptions o;
  EXPECT_DOUBLE_EQ(c.alternatives[0].score - c.alternatives[0].energy, o.component_penalty);
  EXPECT_DOUBLE_EQ(c.alternatives[1].score - c.alternatives[1].energy,
                   2 * o.extra_cusp_penalty);
}

}  // namespace
}  // namespace smoothsketch
