// SPDX-License-Identifier: GPL-3.0-or-later
// Checks shared by the sketch readers: coordinates must be finite and of sane magnitude; where
// in the file a message points.
#pragma once
#include <cstddef>
#include <string>

#include "smoothsketch/sketch.hpp"

namespace smoothsketch::sketch_detail {

// Largest accepted |coordinate| in the input (screen units); larger ones are rejected so
// that differences and squared lengths never overflow.
inline constexpr double kMaxAbsCoordinate = 1e12;

// Throws Error naming the stroke and point when a coordinate is NaN, infinite or huge.
void check_coordinate(double v, int stroke, int point);

// Point-count checks every reader applies: >= 2 points, >= 3 for a closed stroke.
void check_point_count(const Stroke& s, int stroke);

// "line L, column C" (1-based) of the character at byte `offset` of `text` (its end when past it).
std::string line_column(const std::string& text, std::size_t offset);

}  // namespace smoothsketch::sketch_detail
