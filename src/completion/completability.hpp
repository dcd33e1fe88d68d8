// The paper's completability criterion (4.1), part (a) made concrete (design note 7.3): the
// outermost red curve passes no endpoint and every edge on the outer region has it on its
// right. Sufficient, not necessary: used only to explain why no completion was found.
#pragma once
#include <optional>
#include <string>

#include "smoothsketch/sketch.hpp"

namespace smoothsketch::completion {

struct Explanation {
  std::string message;
  int stroke = -1;
  Vec2 where;  // world frame
};

// The first figure-3 problem found: a lone open stroke, a cusp in the outer region, or a
// contour with the outer region on its left (a clockwise outermost contour).
std::optional<Explanation> explain_outer_region(const PreparedSketch& sketch);

}  // namespace smoothsketch::completion
