// SPDX-License-Identifier: GPL-3.0-or-later
// Seeing a completion: an SVG picture and the smoothsketch-completed JSON (with endpoints,
// pairs, energies, alternatives and faces), both in the drawing's own frame.
#pragma once
#include <string>

#include "smoothsketch/completion.hpp"

namespace smoothsketch {

// Screen frame (y down): visible strokes solid, hidden contours dashed, each arc's label at its
// midpoint, visible cusps "C", hidden cusps "H", T-points "T", each region's sheet count.
std::string completion_svg(const PreparedSketch& sketch, const Completion& completion,
                           int alternative);

// smoothsketch-completed JSON of one alternative in the drawing's world frame (x, -y_screen),
// plus "endpoints", "pairs", "alternatives" (energies, scores, topology) and "faces".
std::string completion_json(const PreparedSketch& sketch, const Completion& completion,
                            int alternative, const std::string& name = {});

}  // namespace smoothsketch
