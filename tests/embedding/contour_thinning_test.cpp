// SPDX-License-Identifier: GPL-3.0-or-later
// Contour thinning for the planar mesh: fewer points, none of the dropped ones farther than the
// tolerance from the result, chords within the target and the local width, ends kept.
#include <gtest/gtest.h>

#include <cmath>

#include "embedding/contour_thinning.hpp"

using namespace smoothsketch;
using embedding::thinned_contours;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<Vec2> arc(double r, double from, double to, int n, Vec2 c = {0, 0}) {
  std::vector<Vec2> p;
  for (int i = 0; i <= n; ++i) {
    const double t = from + (to - from) * i / n;
    p.push_back({c.x + r * std::cos(t), c.y + r * std::sin(t)});
  }
  return p;
}

double distance_to_polyline(Vec2 p, const std::vector<Vec2>& l) {
  double best = INFINITY;
  for (size_t k = 0; k + 1 < l.size(); ++k)
    best = std::min(best, std::sqrt(point_segment_distance2(p, l[k], l[k + 1])));
  return best;
}

double longest_chord(const std::vector<Vec2>& l) {
  double m = 0;
  for (size_t k = 0; k + 1 < l.size(); ++k) m = std::max(m, norm(l[k + 1] - l[k]));
  return m;
}
}  // namespace

TEST(ContourThinning, DropsPointsWithinTheToleranceAndKeepsTheEnds) {
  const std::vector<Vec2> line = arc(1.0, 0, kPi, 2000);  // a pen sample every 1.6e-3
  const double max_chord = 0.1, tol = 1e-3;
  const auto out = thinned_contours({line}, max_chord, tol);
  ASSERT_EQ(out.size(), 1u);
  const auto& l = out[0];
  EXPECT_LT(l.size(), line.size() / 10);
  EXPECT_EQ(l.front().x, line.front().x);
  EXPECT_EQ(l.back().x, line.back().x);
  EXPECT_LE(longest_chord(l), max_chord + 1e-12);
  for (Vec2 p : line) EXPECT_LE(distance_to_polyline(p, l), tol + 1e-12);
  // Every kept point is a drawing point.
  for (Vec2 q : l) EXPECT_LT(distance_to_polyline(q, line), 1e-12);
}

TEST(ContourThinning, KeepsACornerAndTheDensityNearWhereCurvesMeet) {
  // Two straight strokes meeting at a right angle at the origin, densely sampled.
  std::vector<Vec2> a, b;
  for (int i = 0; i <= 400; ++i) a.push_back({-1.0 + i / 400.0, 0.0});
  for (int i = 0; i <= 400; ++i) b.push_back({0.0, i / 400.0});
  std::vector<Vec2> bent = a;
  bent.insert(bent.end(), b.begin() + 1, b.end());
  const auto out = thinned_contours({bent}, 0.2, 1e-4);
  bool corner = false;
  for (Vec2 q : out[0]) corner |= norm(q) < 1e-12;
  EXPECT_TRUE(corner);
  // Two edges ending at one point: chords no longer than their distance from it, down to a
  // quarter of the longest chord (the light first pass).
  const auto two = thinned_contours({a, b}, 0.2, 1e-4);
  for (const auto& l : two)
    for (size_t k = 0; k + 1 < l.size(); ++k) {
      const double d = std::min({norm(l[k]), norm(l[k + 1])});
      EXPECT_LE(norm(l[k + 1] - l[k]), std::max(d, 0.05) + 1e-12);
    }
  EXPECT_GT(longest_chord(two[0]), 0.15);  // away from the corner: near the longest allowed
}

TEST(ContourThinning, ChordsStayWithinTheWidthOfAThinRegion) {
  // The two long sides of a strip 0.1 wide, as one edge there and back: straight, so only the
  // width limits the chords (to 0.1, within the 0.05 sampling of the light first pass).
  std::vector<Vec2> strip;
  for (int i = 0; i <= 1000; ++i) strip.push_back({3.0 * i / 1000.0, 0.0});
  for (int i = 1000; i >= 0; --i) strip.push_back({3.0 * i / 1000.0, 0.1});
  const auto out = thinned_contours({strip}, 0.2, 1e-4);
  EXPECT_LT(out[0].size(), strip.size() / 5);
  EXPECT_LE(longest_chord(out[0]), 0.1 + 1e-9);
  std::vector<Vec2> side(strip.begin(), strip.begin() + 1001);
  EXPECT_GT(longest_chord(thinned_contours({side}, 0.2, 1e-4)[0]),
            0.15);  // alone: not held to the width
}

TEST(ContourThinning, ZeroToleranceKeepsEveryPoint) {
  const std::vector<Vec2> line = arc(1.0, 0, 1.0, 100);
  const auto out = thinned_contours({line}, 0.1, 0.0);
  ASSERT_EQ(out[0].size(), line.size());
}
