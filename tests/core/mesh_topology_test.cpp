// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "common/closed_surface.hpp"
#include "smoothsketch/mesh_topology.hpp"

using namespace smoothsketch;

namespace {
TriMesh tetrahedron() {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}
}  // namespace

TEST(MeshTopology, TetrahedronIsClosedOrientedSphere) {
  EXPECT_TRUE(test_common::is_closed_surface(tetrahedron(), test_common::euler_characteristic(2)));
  const MeshTopology t = mesh_topology(tetrahedron());
  EXPECT_EQ(t.genus, 0);
  EXPECT_NEAR(t.signed_volume, 1.0 / 6.0, 1e-12);
}

TEST(MeshTopology, MissingFaceIsOpenAndFlippedFaceIsMisoriented) {
  TriMesh m = tetrahedron();
  m.faces.pop_back();
  EXPECT_EQ(mesh_topology(m).boundary_edges, 3);
  TriMesh f = tetrahedron();
  std::swap(f.faces[0][1], f.faces[0][2]);
  EXPECT_EQ(mesh_topology(f).misoriented_edges, 3);
}
