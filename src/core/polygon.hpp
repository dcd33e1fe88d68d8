// SPDX-License-Identifier: GPL-3.0-or-later
// Point-in-polygon tests for closed polylines: the arrangement places holes with them, the
// labeling counts sheets and samples faces with them.
#pragma once
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::core_detail {

bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p);  // crossing-number rule
int winding_number(const std::vector<Vec2>& closed_poly, Vec2 p);

}  // namespace smoothsketch::core_detail
