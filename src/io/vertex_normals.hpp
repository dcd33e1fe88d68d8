// SPDX-License-Identifier: GPL-3.0-or-later
// Smooth-shading normals for the mesh writers that carry them (OBJ, GLB).
#pragma once
#include <array>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch {

// Unit area-weighted vertex normals, in single precision (what OBJ and GLB store). A vertex
// of no face, or of only degenerate ones, gets +z.
std::vector<std::array<float, 3>> vertex_normals(const TriMesh& mesh);

}  // namespace smoothsketch
