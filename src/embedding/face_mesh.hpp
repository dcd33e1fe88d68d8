// SPDX-License-Identifier: GPL-3.0-or-later
// Constrained Delaunay meshing of the drawing's regions (CGAL Mesh_2), behind plain types so
// CGAL's headers stay inside face_mesh.cpp.
#pragma once
#include <array>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::embedding {

struct MeshInput {
  std::vector<Vec2> points;                  // distinct
  std::vector<std::array<int, 2>> segments;  // constraints; they meet only at shared points
  std::vector<std::array<bool, 2>> meshed;   // per segment: is its left / right side meshed
  double max_edge = 0.05;
  double shape_bound = 0.02;  // CGAL's B = sin^2(smallest angle wanted)
  // Also refuse segments that pass through another input point (CGAL would split them there)
  // and segments that join the same two points.
  bool segments_must_be_edges = false;
};

struct MeshOutput {
  std::vector<Vec2> points;     // the input points (same indices), then Steiner points
  std::vector<int> on_segment;  // per point: the segment a Steiner point lies inside, else -1
  std::vector<Tri> triangles;   // counter-clockwise, inside the meshed regions
};

// One mesh of all meshed regions at once, so regions that share a boundary share its points.
// Constraint segments are not refined (Steiner points go inside the regions only).
MeshOutput mesh_regions(const MeshInput& in);

}  // namespace smoothsketch::embedding
