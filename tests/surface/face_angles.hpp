// SPDX-License-Identifier: GPL-3.0-or-later
// Test helper: the angle between two faces' normals, the per-edge measure of smoothness.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::fixtures {

inline Vec3 face_unit_normal(const TriMesh& m, int f) {
  const Vec3 &a = m.vertices[m.faces[f][0]], &b = m.vertices[m.faces[f][1]],
             &c = m.vertices[m.faces[f][2]];
  const Vec3 n = cross(sub(b, a), sub(c, a));
  const double l = norm(n);
  return Vec3{n[0] / l, n[1] / l, n[2] / l};
}

// In degrees.
inline double face_angle(const TriMesh& m, int f, int g) {
  return std::acos(std::clamp(dot(face_unit_normal(m, f), face_unit_normal(m, g)), -1.0, 1.0)) *
         180 / std::numbers::pi;
}

// The largest angle between two faces sharing an edge (edge_faces: an edge's two faces, the
// second -1 on a boundary), in degrees.
inline double worst_face_angle(const TriMesh& m,
                               const std::vector<std::array<int, 2>>& edge_faces) {
  double worst = 0;
  for (const auto& f : edge_faces)
    if (f[1] >= 0) worst = std::max(worst, face_angle(m, f[0], f[1]));
  return worst;
}

}  // namespace smoothsketch::fixtures
