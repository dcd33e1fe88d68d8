// SPDX-License-Identifier: GPL-3.0-or-later
// Depth across the thin lip next to a cusp (surface stage, private).
//
// Next to a cusp the visible fold and the hidden fold that continues it run side by side, a
// lip of width w between them, and the lip's own sheet bulges by k sqrt(h) ~ w toward the
// sheet in front. A base smooth over the drawing's scale leaves both folds at about one depth,
// so that bulge meets the sheet in front, and the sheets cross or crease where the order
// pushes them apart. Whitney's cusp (image (x, y^3 + x y), depth y) puts the two folds at
// depths +-a where the lip is w = 4 a^3 wide: the visible fold lies in front of the hidden one
// by L^(2/3) (2 w)^(1/3), L the shape's scale, so the lip's sheet stands steep between them.
#pragma once
#include <vector>

#include "smoothsketch/embedding.hpp"
#include "surface_steps.hpp"
#include "thin_plate_base.hpp"

namespace smoothsketch::surface {

struct CuspLipOptions {
  double scale = 1.0;  // L: the thickest body's inflation height (normalized frame)
  // On the model's depth difference: the drawing says nothing of how far the shape reaches
  // along the line of sight at a cusp; 1 (L itself) made every lip a deep pleat, 0.15 held
  // the corpus best (docs/surface.md).
  double depth_factor = 0.15;
  double max_width = 0.5;  // lips up to this wide, times L
};

// For every cusp of the embedding (a planar vertex where a visible and a hidden fold leave on
// one side), each vertex along the visible branch and the nearest vertex along the hidden one:
// base[visible] - base[hidden] >= depth_factor L^(2/3) (2 w)^(1/3) (fold vertices have no inflation
// term, so this is their depth difference). A branch ends at the next planar vertex of the drawing
// (a T-junction, a crossing) or where the lip is wider than max_width x L.
std::vector<PairBound> cusp_lip_bounds(const Embedding& embedding, const EdgeTable& edges,
                                       const Patches& patches, const CuspLipOptions& options);

}  // namespace smoothsketch::surface
