// SPDX-License-Identifier: GPL-3.0-or-later
// Adaptive isotropic remeshing onto the smooth lift: Botsch & Kobbelt's (2004) split /
// collapse / flip / tangential-relaxation loop with a target edge length per point (a sizing
// field over the embedding), every vertex kept on the lift of its own patch. CGAL 5.5's
// isotropic remeshing takes one target per call (graded sizes go zone by zone, borders frozen)
// and projects by closest points onto a refined copy of the lift.
//
// What keeps it from coarser meshes is the lift itself (a sharp rim along the lips next to
// cusps), not the remesher: a posteriori refinement where the remeshed surface bent most did
// not lower the dihedral p99, so it is not here.
//
// Cost (bean.json at --resolution 0.4, 6.3k faces): ~100M instructions, 3.7x fewer than a
// plain loop, because split sweeps look only at faces changed since the last sweep, refusals
// are not retried unchanged, and the lift's fields are evaluated once per Gauss-Newton step
// from packed per-face data.
#pragma once
#include <vector>

#include "lift_surface.hpp"
#include "smoothsketch/deadline.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

struct AdaptiveRemeshOptions {
  int iterations = 3;            // split / collapse / flip / relax rounds
  double min_target = 1e-3;      // smallest target edge (normalized frame)
  double grading = 0.35;         // most growth of the target per unit of distance
  size_t max_vertices = 400000;  // splits stop past this
  std::vector<bool> pinned;      // per input vertex: never removed (over a cusp or T-junction)
  Deadline deadline;
};

struct AdaptiveRemeshStats {
  int splits = 0, collapses = 0, flips = 0;
};

// `lifted` is the lift over the embedding (its faces are the surface's triangles);
// `vertex_target` one target edge length per embedding vertex.
RemeshResult adaptive_remesh(const TriMesh& lifted, const LiftSurface& surface,
                             const Patches& patches, const EdgeTable& edges,
                             std::vector<double> vertex_target,
                             const AdaptiveRemeshOptions& options = {},
                             AdaptiveRemeshStats* stats = nullptr);

}  // namespace smoothsketch::surface
