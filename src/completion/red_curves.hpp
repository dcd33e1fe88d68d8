// SPDX-License-Identifier: GPL-3.0-or-later
// Red curves (paper 4.1, docs/design.md 7.3): the boundary walks of the visible drawing's faces,
// pushed slightly into each face, with the endpoints each walk passes. Criterion (b): every red
// curve but the outer region's passes as many stroke starts (S) as ends (E). Sufficient, not
// necessary (a hidden contour may pass under a visible one), so it only explains failures.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "completability.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch::completion {

struct Passage {
  int endpoint = -1;  // index into PreparedSketch::endpoints
  bool start = false;
  bool cusp = false;
};

struct RedCurve {
  std::vector<Passage> passages;             // in walking order, the face on the left
  std::vector<std::pair<Vec2, Vec2>> edges;  // the walk's edges, in order
  std::vector<int> strokes;                  // the strokes the walk runs along
};

std::vector<RedCurve> red_curves(const PreparedSketch& sketch);
// "StEc" for a T start then a cusp end (docs/design.md 7.3's notation).
std::string passage_sequence(const RedCurve& curve);
// The first red curve off the outer region with unequal starts and ends, explained.
std::optional<Explanation> explain_unbalanced_region(const PreparedSketch& sketch,
                                                     const OuterRegion& outer);

}  // namespace smoothsketch::completion
