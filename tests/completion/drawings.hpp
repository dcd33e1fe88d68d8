// SPDX-License-Identifier: GPL-3.0-or-later
// Small hand-built drawings for the completion tests and the benchmark (world frame, y up).
#pragma once
#include <cmath>
#include <numbers>
#include <vector>

#include "test_prepare.hpp"

namespace smoothsketch::testing {

inline Stroke circle(Vec2 c, double r, int n, bool ccw = true) {
  Stroke s;
  s.closed = true;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n * (ccw ? 1 : -1);
    s.points.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return s;
}

// The arc of circle (c, r) from angle a0 to a1 (counter-clockwise), with about `spacing` steps.
inline Stroke arc(Vec2 c, double r, double a0, double a1, double spacing) {
  Stroke s;
  const int n = std::max(4, static_cast<int>(std::ceil(r * (a1 - a0) / spacing)));
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    s.points.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return s;
}

// A row of `n` circles, each partly behind the previous one (two T-points per hidden circle):
// 2 (n - 1) endpoints; the expected completion closes every circle behind its neighbour.
inline std::vector<Stroke> circle_chain(int n, Vec2 origin, double r, double spacing) {
  std::vector<Stroke> out;
  out.push_back(
      circle(origin, r, std::max(24, static_cast<int>(2 * std::numbers::pi * r / spacing))));
  const double d = 1.5 * r;
  // circle k+1 (centre +d along x) meets circle k where cos(a) = d / (2r) seen from circle k+1's
  // centre: the visible arc runs counter-clockwise outside circle k.
  const double half = std::acos(d / (2 * r));  // angle at circle k+1's centre, from -x axis
  for (int k = 1; k < n; ++k) {
    const Vec2 c{origin.x + k * d, origin.y};
    out.push_back(arc(c, r, -std::numbers::pi + half, std::numbers::pi - half, spacing));
  }
  return out;
}

inline std::vector<Stroke> chains(int rows, int per_row, double r, double spacing) {
  std::vector<Stroke> all;
  const double width = (per_row - 1) * 1.5 * r + 2 * r;
  for (int row = 0; row < rows; ++row) {
    const double y = rows == 1 ? 0 : -0.85 + 1.7 * row / (rows - 1);
    auto c = circle_chain(per_row, {-width / 2 + r, y}, r, spacing);
    all.insert(all.end(), c.begin(), c.end());
  }
  return all;
}

}  // namespace smoothsketch::testing
