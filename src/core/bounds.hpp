// SPDX-License-Identifier: GPL-3.0-or-later
// Axis-aligned bounds of a set of points, for the stages' grids and pictures.
#pragma once
#include <algorithm>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::core_detail {

// Empty (x0 > x1) until the first point.
struct Bounds2 {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(Vec2 p) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
};

inline Bounds2 bounds(const std::vector<Vec2>& points) {
  Bounds2 b;
  for (Vec2 p : points) b.add(p);
  return b;
}

}  // namespace smoothsketch::core_detail
