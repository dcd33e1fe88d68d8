// SPDX-License-Identifier: GPL-3.0-or-later
// The one check every stage's output mesh must pass, shared by the tests of several stages:
// a closed, edge-manifold, consistently oriented surface, normals outward, of a given topology.
#pragma once
#include <gtest/gtest.h>

#include <optional>
#include <sstream>

#include "smoothsketch/mesh_topology.hpp"

namespace smoothsketch::test_common {

// The topology asked for; an unset figure is not checked.
struct SurfaceTopology {
  std::optional<int> genus;
  std::optional<int> euler_characteristic;
  int components = 1;
};

inline SurfaceTopology genus(int g, int components = 1) {
  SurfaceTopology t;
  t.genus = g;
  t.components = components;
  return t;
}
inline SurfaceTopology euler_characteristic(int chi, int components = 1) {
  SurfaceTopology t;
  t.euler_characteristic = chi;
  t.components = components;
  return t;
}
inline SurfaceTopology components(int n) {
  SurfaceTopology t;
  t.components = n;
  return t;
}

// Success when `mesh` is a closed surface (see above) with `want`'s topology; otherwise a
// failure that says each way it is not.
inline ::testing::AssertionResult is_closed_surface(const TriMesh& mesh, SurfaceTopology want) {
  const MeshTopology t = mesh_topology(mesh);
  std::ostringstream bad;
  if (!t.closed()) bad << " open (" << t.boundary_edges << " boundary edges);";
  if (!t.edge_manifold()) bad << " not edge-manifold (" << t.nonmanifold_edges << " edges);";
  if (!t.oriented()) bad << " inconsistently oriented (" << t.misoriented_edges << " edges);";
  if (!(t.signed_volume > 0)) bad << " inside out (signed volume " << t.signed_volume << ");";
  if (want.genus && t.genus != *want.genus) bad << " genus " << t.genus << ";";
  if (want.euler_characteristic && t.euler_characteristic != *want.euler_characteristic)
    bad << " Euler characteristic " << t.euler_characteristic << ";";
  if (t.components != want.components) bad << " " << t.components << " components;";
  if (bad.str().empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "the mesh is" << bad.str() << " wanted genus "
         << (want.genus ? std::to_string(*want.genus) : "any") << ", Euler characteristic "
         << (want.euler_characteristic ? std::to_string(*want.euler_characteristic) : "any") << ", "
         << want.components << " components";
}

}  // namespace smoothsketch::test_common
