// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothsketch/geometry.hpp"

#include <cstdio>

namespace smoothsketch {

std::string point_text(Vec2 p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", p.x, p.y);
  return buf;
}

}  // namespace smoothsketch
