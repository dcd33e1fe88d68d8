// SPDX-License-Identifier: GPL-3.0-or-later
// Depths of the cluster vertices: the paper's mass-spring system (section 5.1).
#pragma once
#include <vector>

#include "smoothsketch/embedding.hpp"
#include "smoothsketch/panels.hpp"

namespace smoothsketch::embedding {

struct ClusterDepths {
  std::vector<double> z;  // per cluster; larger = nearer the viewer
  int iterations = 0;
  bool converged = false;
  int stacks_resorted = 0;
};

// Ordering springs between consecutive clusters of a stack (rest length 1, force C e^(1-d) for
// d < 1) and zero-rest-length springs (constant k) between clusters joined by an M-edge; vertices
// move only in z. Relaxed to equilibrium by exact coordinate descent (see the .cpp); stops when
// a sweep moves no coordinate by more than options.spring_tolerance, or after
// options.spring_max_iterations sweeps. Afterwards every stack is checked to be strictly
// ordered, front to back, with a gap of at least 0.05, and re-sorted when it is not.
ClusterDepths relax_cluster_depths(const PanelComplex& pc, const EmbeddingOptions& options);

}  // namespace smoothsketch::embedding
