// Stage 5: from the topological embedding to a smooth, inflated, embedded surface.
#pragma once
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/geometry.hpp"

namespace smoothsketch {

struct SurfaceOptions {
  double resolution = 1.0;  // > 1 finer
  double inflation = 1.0;   // 1 = round (a circle becomes a sphere)
  double smoothing = 1.0;   // 0 = none
};

TriMesh smooth_surface(const Embedding& embedding, const SurfaceOptions& options = {});

}  // namespace smoothsketch
