// SPDX-License-Identifier: GPL-3.0-or-later
// Transverse crossings of closed polylines, found in floating point through a uniform grid.
#pragma once
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::arrangement_detail {

// Crossing of segment sa of curve ca (at parameter ta) with segment sb of curve cb (at tb).
struct SegmentCrossing {
  int ca, sa, cb, sb;
  double ta, tb;
  Vec2 p;
};

// Throws smoothsketch::Error, saying where in the drawing's coordinates (`frame`), for
// overlapping or touching segments and for crossings at an angle whose sine is below min_sine.
std::vector<SegmentCrossing> find_crossings(const std::vector<std::vector<Vec2>>& curves,
                                            const Frame& frame, double min_sine = 0);

}  // namespace smoothsketch::arrangement_detail
