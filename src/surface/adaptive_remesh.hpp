// Adaptive isotropic remeshing onto the smooth lift: Botsch & Kobbelt's (2004) split /
// collapse / flip / tangential-relaxation loop with a target edge length per point (a sizing
// field over the embedding), every vertex kept on the lift of its own patch. CGAL 5.5's
// isotropic remeshing takes one target per call; graded sizes through it cost ~20 us per output
// face (zones remeshed one by one, their borders frozen), too slow for interactive use.
//
// The sizing is refined a posteriori: where the remeshed surface still bends more than the
// aim between neighbouring faces, the field shrinks there (graded into its surroundings) and
// the loop runs again, so curvature the sizing model did not foresee (cusp lips, saddles) is
// resolved without a constant tied to the drawing.
#pragma once
#include <vector>

#include "smoothsketch/deadline.hpp"
#include "surface/lift_surface.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch::surface {

struct AdaptiveRemeshOptions {
  int iterations = 3;           // split / collapse / flip / relax rounds per sizing
  int refinement_rounds = 0;    // sizing refinements after the first rounds
  double aim_dihedral_deg = 9;  // largest angle between neighbouring faces the refinement aims at
  double min_target = 1e-3;     // smallest target edge (normalized frame)
  double grading = 0.35;        // most growth of the target per unit of distance
  size_t max_vertices = 400000; // splits stop past this
  Deadline deadline;
};

struct AdaptiveRemeshStats {
  int splits = 0, collapses = 0, flips = 0;
  double max_dihedral_deg = 0;  // after the last round
};

// `lifted` is the lift over the embedding (its faces are the surface's triangles);
// `vertex_target` one target edge length per embedding vertex.
RemeshResult adaptive_remesh(const TriMesh& lifted, const LiftSurface& surface, const Patches& patches,
                             const EdgeTable& edges, std::vector<double> vertex_target,
                             const AdaptiveRemeshOptions& options = {}, AdaptiveRemeshStats* stats = nullptr);

}  // namespace smoothsketch::surface
