// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's surface chain (SurfaceMethod::Paper), private to the surface stage.
#pragma once
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/surface.hpp"

namespace smoothsketch::surface {

// From the topological embedding (its own depths, not the lift): remesh, Taubin, constant
// pressure mass-spring inflation, optional anisotropic smoothing. May self-intersect.
TriMesh paper_surface(const Embedding& embedding, const SurfaceOptions& options,
                      SurfaceReport& report);

}  // namespace smoothsketch::surface
