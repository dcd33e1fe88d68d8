// SPDX-License-Identifier: GPL-3.0-or-later
#include "input_checks.hpp"

#include <algorithm>
#include <cmath>

#include "smoothsketch/error.hpp"

namespace smoothsketch::sketch_detail {

void check_coordinate(double v, int stroke, int point) {
  if (std::isnan(v))
    throw Error("coordinate is NaN", stroke, point, "every coordinate must be a finite number");
  if (std::isinf(v))
    throw Error("coordinate is infinite", stroke, point,
                "every coordinate must be a finite number");
  if (std::fabs(v) > kMaxAbsCoordinate)
    throw LimitError("coordinate is too large (|value| > 1e12)", stroke, point,
                     "rescale the drawing");
}

void check_point_count(const Stroke& s, int stroke) {
  if (s.closed && s.points.size() < 3)
    throw Error("closed stroke has fewer than 3 points", stroke, -1,
                "a closed stroke needs at least 3 points");
  if (s.points.size() < 2)
    throw Error("stroke has fewer than 2 points", stroke, -1, "a stroke needs at least 2 points");
}

std::string line_column(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

}  // namespace smoothsketch::sketch_detail
