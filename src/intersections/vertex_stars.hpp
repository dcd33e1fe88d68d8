// SPDX-License-Identifier: GPL-3.0-or-later
// The faces around each vertex of a triangle mesh in fan order, whether the mesh is an oriented
// manifold, and which vertex stars are certified embedded (no two of their faces meet except
// along the edges / the vertex they share), for the self-intersection test.
#pragma once
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::eval {

struct VertexStars {
  // Every face's corners are distinct vertices, every directed edge is in one face at most and
  // the faces around each vertex form one fan (closed, or open at a boundary). Only then are
  // the fields below filled.
  bool manifold = false;
  // The faces around v: face[first[v] .. first[v + 1]), in the mesh's order.
  std::vector<int> first, face;
  // v's star projects one-to-one along some direction: its fan is closed, and seen along the
  // direction every face of it turns counter-clockwise by a clear margin and the fan winds once
  // around v. Floating-point rounding cannot fake it (the margin is 10^5 times the error).
  std::vector<char> certified;
};

VertexStars vertex_stars(const TriMesh& mesh);

}  // namespace smoothsketch::eval
