// SPDX-License-Identifier: GPL-3.0-or-later
// Self-intersection test of a triangle mesh (exact predicates).
#pragma once
#include <utility>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch {

// Pairs of faces that intersect other than along the edges / vertices they share, plus (f, f)
// for each face whose corners are collinear: exactly the pairs CGAL PMP's self_intersections
// reports (in another order). Stops after max_pairs pairs (0 = no limit). Throws
// smoothsketch::Error when the mesh is not a polygon mesh CGAL can build (e.g. non-manifold
// edges, a misoriented face, a corner that is not a vertex).
//
// Pairs sharing a vertex whose star is certified embedded (see eval/vertex_stars.hpp) are not
// tested; the rest go through a bounding-volume hierarchy and CGAL's exact predicates. A mesh
// that is not an oriented manifold (with or without boundary), or has a coordinate that is not
// finite or not below 1e30 in magnitude, goes to the reference below.
std::vector<std::pair<int, int>> self_intersecting_pairs(const TriMesh& mesh, size_t max_pairs = 0);

// The same, restricted to pairs with at least one face in `faces` (indices out of range are
// ignored): for a mesh known to be free of intersections except where those faces moved.
std::vector<std::pair<int, int>> self_intersecting_pairs_touching(const TriMesh& mesh,
                                                                  const std::vector<int>& faces,
                                                                  size_t max_pairs = 0);

// The slow references: CGAL PMP::self_intersections on a Surface_mesh, every pair of faces
// whose boxes overlap tested exactly (about 8x slower on a pipeline mesh). What the two
// functions above must agree with; tests compare them.
std::vector<std::pair<int, int>> self_intersecting_pairs_reference(const TriMesh& mesh,
                                                                   size_t max_pairs = 0);
std::vector<std::pair<int, int>> self_intersecting_pairs_touching_reference(
    const TriMesh& mesh, const std::vector<int>& faces, size_t max_pairs = 0);

}  // namespace smoothsketch
