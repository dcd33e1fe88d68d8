// PLY, STL and GLB store 32-bit floats: a coordinate beyond their range is an error (a cast
// would be undefined and write inf); tiny ones may lose precision or flush to 0, which is fine.
#pragma once
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <limits>
#include <string>

#include "smoothsketch/error.hpp"

namespace smoothsketch::io_detail {

inline float checked_float(double v, std::size_t vertex, int axis, const char* format) {
  if (std::isfinite(v) && std::fabs(v) <= static_cast<double>(std::numeric_limits<float>::max()))
    return static_cast<float>(v);
  char value[32];
  std::snprintf(value, sizeof value, "%.6g", v);
  throw IoError("vertex " + std::to_string(vertex) + " has " + "xyz"[axis] + " = " + value +
                    ", which a " + format + " file cannot store (32-bit floats: |value| <= 3.4e38)",
                -1, -1, "write .obj (full double precision) or scale the drawing down");
}

}  // namespace smoothsketch::io_detail
