// SPDX-License-Identifier: GPL-3.0-or-later
// Each energy term of the paper (4.2) against hand-computed values, and the endpoint table (3.2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "completion/energy.hpp"
#include "completion/pairs.hpp"
#include "drawings.hpp"

namespace smoothsketch {
namespace {

using namespace completion;
constexpr double pi = std::numbers::pi;

TEST(Energy, EndpointTermIsZeroThenOneThenExponentialAndContinuous) {
  EXPECT_EQ(endpoint_energy(0.0), 0.0);
  EXPECT_EQ(endpoint_energy(0.3), 0.0);
  EXPECT_EQ(endpoint_energy(0.3001), 1.0);
  EXPECT_EQ(endpoint_energy(1.5), 1.0);
  EXPECT_EQ(endpoint_energy(2.5), 1.0);
  EXPECT_NEAR(endpoint_energy(3.0), std::exp(0.5), 1e-12);
  EXPECT_NEAR(endpoint_energy(pi), std::exp(pi - 2.5), 1e-12);
  EXPECT_NEAR(endpoint_energy(2.5 + 1e-9), 1.0, 1e-8);  // continuous at eps2
}

TEST(Energy, CurveTermIsExpOfLengthTimesTotalTurning) {
  EXPECT_EQ(curve_energy({{{0, 0}, {0.5, 0}, {1, 0}}}), 0.0);  // straight: no turning at any length
  // (0,0) -> (1,0) -> (1,1): length 2, one right angle.
  EXPECT_NEAR(curve_energy({{{0, 0}, {1, 0}, {1, 1}}}), std::exp(2.0) * pi / 2, 1e-12);
  // |dtheta| adds left and right turns: a zig-zag of +45 and -45 degrees.
  EXPECT_NEAR(curve_energy({{{0, 0}, {1, 0}, {2, 1}, {3, 1}}}),
              std::exp(2 + std::sqrt(2.0)) * pi / 2, 1e-12);
  // Two pieces joined at a hidden cusp: lengths add, the reversal itself is not a turn.
  EXPECT_NEAR(curve_energy({{{0, 0}, {1, 0}}, {{1, 0}, {0, 0.1}}}), 0.0, 1e-12);
}

TEST(Energy, BezierHandlesSitAtOneThirdOfTheDistance) {
  const Bezier b = elastica_bezier({0, 0}, {1, 0}, {3, 0}, {0, 1});
  EXPECT_NEAR(b.p1.x, 1, 1e-12);
  EXPECT_NEAR(b.p1.y, 0, 1e-12);
  EXPECT_NEAR(b.p2.x, 3, 1e-12);
  EXPECT_NEAR(b.p2.y, -1, 1e-12);
  const auto P = sample(b, kEnergySamples);
  ASSERT_EQ(P.size(), 17u);
  EXPECT_NEAR(P[8].x, 0.125 * 0 + 0.375 * 1 + 0.375 * 3 + 0.125 * 3, 1e-12);
  EXPECT_NEAR(P[8].y, 0.375 * -1, 1e-12);
}

// Pair energies through path_options on a hand-built drawing: two circles, the second partly
// behind the first, give one T->T pair.
TEST(Energy, PairEnergyIsCurvePlusEndpointTerm) {
  const PreparedSketch ps = testing::prepare_world(testing::circle_chain(2, {-0.4, 0}, 0.5, 0.01));
  const auto eps = endpoint_table(ps);
  ASSERT_EQ(eps.size(), 2u);
  const int e = eps[0].info.is_end ? 0 : 1, s = 1 - e;
  PathContext ctx;
  ctx.sketch = &ps;
  ctx.endpoints = &eps;
  const auto opts = path_options(e, s, ctx);
  ASSERT_FALSE(opts.empty());
  const HiddenPath& arc = opts[0].path;
  EXPECT_EQ(arc.kind, PathKind::Arc);
  // By hand: the 16-segment polyline of the Bezier from the E-T to the S-T along their tangents.
  const Vec2 pe = eps[e].info.position, ps_ = eps[s].info.position, te = eps[e].info.tangent,
             ts = eps[s].info.tangent;
  const double D = norm(ps_ - pe);
  const Vec2 c1 = pe + (D / 3) * te, c2 = ps_ - (D / 3) * ts;
  double length = 0, turning = 0;
  Vec2 prev_dir{0, 0};
  for (int i = 1; i <= 16; ++i) {
    auto B = [&](double t) {
      const double u = 1 - t;
      return u * u * u * pe + 3 * u * u * t * c1 + 3 * u * t * t * c2 + t * t * t * ps_;
    };
    const Vec2 d = B(i / 16.0) - B((i - 1) / 16.0);
    length += norm(d);
    if (i > 1) turning += std::abs(std::atan2(cross(prev_dir, d), dot(prev_dir, d)));
    prev_dir = d;
  }
  EXPECT_NEAR(arc.e_curve, std::exp(length) * turning, 1e-9);
  const double angle = std::acos(std::clamp(dot(te, ts), -1.0, 1.0));
  EXPECT_NEAR(arc.e_endpoints, angle <= 0.3 ? 0 : angle <= 2.5 ? 1 : std::exp(angle - 2.5), 1e-12);
  EXPECT_NEAR(arc.energy, arc.e_curve + arc.e_endpoints, 1e-12);
}

// docs/design.md 3.2: hidden ray, oriented tangent and label per endpoint kind.
TEST(Endpoints, TableFollowsTheDesignNote) {
  std::vector<Stroke> strokes{testing::circle({0, 0}, 0.9, 200)};
  // A T stem leaving the circle's top to the outside... no: an arc inside ending in cusps,
  // and a circle partly behind the big one (two T's).
  strokes.push_back(testing::arc({0, -0.9}, 0.6, 0.35 * pi, 0.65 * pi, 0.01));
  const auto behind = testing::circle_chain(2, {0.3, 0}, 0.6, 0.01);
  (void)behind;
  const PreparedSketch ps = testing::prepare_world(strokes);
  const auto eps = endpoint_table(ps);
  ASSERT_EQ(eps.size(), 2u);
  for (const auto& g : eps) {
    EXPECT_FALSE(g.info.is_t);
    EXPECT_EQ(g.info.hidden_label, 1);
    const Vec2 t = g.stroke_tangent;
    EXPECT_NEAR(dot(g.info.tangent, t), -1, 1e-12);                  // cusp: opposite
    EXPECT_NEAR(dot(g.info.ray, t), g.info.is_end ? -1 : 1, 1e-12);  // E: -t, S: +t
  }
  const PreparedSketch blobs =
      testing::prepare_world(testing::circle_chain(2, {-0.4, 0}, 0.5, 0.01));
  for (const auto& g : endpoint_table(blobs)) {
    EXPECT_TRUE(g.info.is_t);
    EXPECT_EQ(g.info.hidden_label, 2);
    const Vec2 t = g.stroke_tangent;
    EXPECT_NEAR(dot(g.info.tangent, t), 1, 1e-12);                   // T: the tangent ray
    EXPECT_NEAR(dot(g.info.ray, t), g.info.is_end ? 1 : -1, 1e-12);  // E: +t, S: -t
    // The hidden continuation crosses to the occluder's left (its surface side).
    const auto& e = blobs.endpoints[g.info.endpoint];
    const auto& O = blobs.strokes[e.occluder].points;
    const Vec2 o = normalized(O[(e.occluder_point + 1) % O.size()] - O[e.occluder_point]);
    EXPECT_GT(cross(o, g.info.ray), 0);
  }
}

}  // namespace
}  // namespace smoothsketch
