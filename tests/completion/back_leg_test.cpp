// SPDX-License-Identifier: GPL-3.0-or-later
// Paper figure 13, the back leg: a body and a leg behind it (two T-points, no visible cusp).
// Beyond the paper: the leg joins the body through two hidden cusps and a U-shaped hidden
// contour (one component, the default by the one-body prior); the paper's arc, a leg floating
// behind as a separate blob, is the alternative.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "drawings.hpp"
#include "smoothsketch/completion.hpp"
#include "smoothsketch/completion_report.hpp"

namespace smoothsketch {
namespace {

PreparedSketch back_leg() {
  std::vector<Stroke> s;
  Stroke body;
  body.closed = true;
  for (int i = 0; i < 240; ++i) {
    const double a = 2 * 3.141592653589793 * i / 240;
    body.points.push_back({0.9 * std::cos(a), 0.2 + 0.5 * std::sin(a)});
  }
  s.push_back(body);
  // The leg: down on the left, round the foot, up on the right (surface on its left).
  auto bottom = [](double x) { return 0.2 - 0.5 * std::sqrt(1 - (x / 0.9) * (x / 0.9)); };
  Stroke leg;
  for (int i = 0; i <= 40; ++i)
    leg.points.push_back({-0.2, bottom(-0.2) - (bottom(-0.2) + 0.6) * i / 40.0});
  for (int i = 1; i < 30; ++i) {
    const double a = 3.141592653589793 * (1 + static_cast<double>(i) / 30);
    leg.points.push_back({0.2 * std::cos(a), -0.6 + 0.2 * std::sin(a)});
  }
  for (int i = 0; i <= 40; ++i) leg.points.push_back({0.2, -0.6 + (bottom(0.2) + 0.6) * i / 40.0});
  s.push_back(leg);
  return testing::prepare_world(s);
}

TEST(BackLeg, OffersTheOneBodyCompletionThroughTwoHiddenCusps) {
  const PreparedSketch ps = back_leg();
  ASSERT_EQ(ps.endpoints.size(), 2u);
  for (const auto& e : ps.endpoints) ASSERT_EQ(e.kind, EndpointKind::TJunction);
  const Completion c = complete_drawing(ps);
  ASSERT_GE(c.alternatives.size(), 2u);
  int floating = -1;
  for (size_t k = 0; k < c.alternatives.size(); ++k)
    if (c.alternatives[k].paths[0].kind == PathKind::Arc) floating = static_cast<int>(k);
  ASSERT_GT(floating, 0);
  EXPECT_EQ(c.alternatives[floating].components, 2);  // the paper's arc: a leg floating behind
  const auto& a = c.alternatives[0];
  EXPECT_EQ(a.paths[0].kind, PathKind::TwoCuspsU);
  EXPECT_EQ(a.components, 1);
  EXPECT_EQ(a.genus, 0);
  EXPECT_EQ(a.paths[0].hidden_cusps.size(), 2u);
  // Both hidden cusps lie inside the body, above the T-points, and the U between them dips
  // below them but stays above the T-points.
  const auto& P = a.paths[0].points;
  const double t_level = ps.endpoints[0].position.y;
  for (int k : a.paths[0].hidden_cusps) EXPECT_GT(P[k].y, t_level);
  for (int i = a.paths[0].hidden_cusps[0]; i <= a.paths[0].hidden_cusps[1]; ++i)
    EXPECT_GT(P[i].y, t_level);
  if (const char* dir = std::getenv("SMOOTHSKETCH_DUMP_DIR"))
    for (size_t k = 0; k < c.alternatives.size(); ++k)
      std::ofstream(std::string(dir) + "/back_leg." + std::to_string(k) + ".svg")
          << completion_svg(ps, c, int(k));
}

}  // namespace
}  // namespace smoothsketch
