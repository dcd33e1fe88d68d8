// Placeholder until smoothing lands: returns the embedding unchanged.
#include "smoothsketch/surface.hpp"

namespace smoothsketch {
TriMesh smooth_surface(const Embedding& e, const SurfaceOptions&) { return e.mesh; }
}  // namespace smoothsketch
