// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "smoothsketch/self_intersections.hpp"

using namespace smoothsketch;

namespace {
TriMesh tetrahedron(double dx) {
  TriMesh m;
  m.vertices = {{dx, 0, 0}, {dx + 1, 0, 0}, {dx, 1, 0}, {dx, 0, 1}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}
TriMesh merged(const TriMesh& a, const TriMesh& b) {
  TriMesh m = a;
  const int n = static_cast<int>(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (Tri f : b.faces) m.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
  return m;
}
}  // namespace

TEST(SelfIntersections, SingleTetrahedronHasNone) {
  EXPECT_TRUE(self_intersecting_pairs(tetrahedron(0)).empty());
}

TEST(SelfIntersections, OverlappingTetrahedraIntersectAndSeparateOnesDoNot) {
  EXPECT_FALSE(self_intersecting_pairs(merged(tetrahedron(0), tetrahedron(0.3))).empty());
  EXPECT_TRUE(self_intersecting_pairs(merged(tetrahedron(0), tetrahedron(3))).empty());
  EXPECT_EQ(self_intersecting_pairs(merged(tetrahedron(0), tetrahedron(0.3)), 1).size(), 1u);
}
