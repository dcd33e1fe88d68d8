// Self-intersection test of a triangle mesh (CGAL Polygon Mesh Processing, exact predicates).
#pragma once
#include <utility>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch {

// Pairs of faces that intersect other than along the edges / vertices they share.
// Stops after max_pairs pairs (0 = no limit). Throws smoothsketch::Error when the mesh is not
// a polygon mesh CGAL can build (e.g. non-manifold edges).
std::vector<std::pair<int, int>> self_intersecting_pairs(const TriMesh& mesh, size_t max_pairs = 0);

// The same, restricted to pairs with at least one face in `faces`: for a mesh known to be
// free of intersections except where those faces moved, at the cost of testing those faces
// and the ones their bounding boxes overlap, not the whole mesh.
std::vector<std::pair<int, int>> self_intersecting_pairs_touching(const TriMesh& mesh, const std::vector<int>& faces,
                                                                  size_t max_pairs = 0);

}  // namespace smoothsketch
