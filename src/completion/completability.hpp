// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's completability criterion (4.1), part (a) made concrete (docs/design.md 7.3): the
// outermost red curve passes no endpoint and every edge on the outer region has it on its
// right. Sufficient, not necessary: used only to explain why no completion was found. Part (b)
// is in red_curves.hpp.
#pragma once
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "smoothsketch/sketch.hpp"

namespace smoothsketch::completion {

struct Explanation {
  std::string message;
  int stroke = -1;
  Vec2 where;  // world frame
};

// The outer region of the visible drawing (where no view ray meets the surface), by a flood
// fill on a fine grid from its border, blocked by the strokes (T-points are snapped, so the
// strokes leave no gaps). Points on or next to a stroke are never outer.
class OuterRegion {
 public:
  explicit OuterRegion(const PreparedSketch& s);
  double cell() const { return h_; }
  bool outer(Vec2 p) const;

 private:
  int cell_x(double x) const { return std::clamp(static_cast<int>((x - ox_) / h_), 0, nx_ - 1); }
  int cell_y(double y) const { return std::clamp(static_cast<int>((y - oy_) / h_), 0, ny_ - 1); }
  int index(int x, int y) const { return y * nx_ + x; }
  double h_ = 1, ox_ = 0, oy_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<unsigned char> wall_, outer_;  // bytes, not bits: the fill is the hot loop
};

// The first figure-3 problem found: a lone open stroke, a cusp in the outer region, or a
// contour with the outer region on its left (a clockwise outermost contour).
// `region`: the sketch's OuterRegion when the caller has it already (else it is built).
std::optional<Explanation> explain_outer_region(const PreparedSketch& sketch,
                                                const OuterRegion* region = nullptr);

}  // namespace smoothsketch::completion
