// SPDX-License-Identifier: GPL-3.0-or-later
// Williams' paneling of a planar arrangement with sheet counts: gluings, corners, clusters, their
// depth order, the extra mid-edge vertices and the combinatorial topology of M.
#pragma once
#include "smoothsketch/arrangement.hpp"
#include "smoothsketch/panels.hpp"

namespace smoothsketch::panels {

// Fills everything but the arrangement itself; throws smoothsketch::Error if a cluster is a
// branch point (local degree check) or clusters are inconsistently ordered.
void derive_paneling(const PlanarArrangement& g, PanelComplex& pc);

// Edges that need a mid-edge vertex: two M-edges over them share both end clusters.
std::vector<int> edges_needing_extra_vertex(const PanelComplex& pc);

}  // namespace smoothsketch::panels
