// SPDX-License-Identifier: GPL-3.0-or-later
// Topology facts about a triangle mesh that tests and reports need.
#pragma once
#include "smoothsketch/geometry.hpp"

namespace smoothsketch {

struct MeshTopology {
  int vertices = 0, edges = 0, faces = 0;
  int boundary_edges = 0, nonmanifold_edges = 0, misoriented_edges = 0;
  int components = 0;
  int euler_characteristic = 0;
  int genus = 0;  // total over components, valid when closed and manifold
  double signed_volume = 0;
  bool closed() const { return boundary_edges == 0; }
  bool edge_manifold() const { return nonmanifold_edges == 0; }
  bool oriented() const { return misoriented_edges == 0; }
};

MeshTopology mesh_topology(const TriMesh& mesh);
// Signed enclosed volume (> 0 for a closed mesh with outward normals); cheap, no topology.
double signed_volume(const TriMesh& mesh);

}  // namespace smoothsketch
