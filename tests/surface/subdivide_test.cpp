// SPDX-License-Identifier: GPL-3.0-or-later
// Loop subdivision after smoothing: topology, the outline, the angles between faces, and the
// linear split that serves as the embedded fallback.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "smoothsketch/error.hpp"
#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "surface/embedding_fixtures.hpp"
#include "surface/face_angles.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {
namespace {

// Angle (degrees) between the normals of the two faces of each edge; fold edges (faces of
// different patches) and the rest apart.
struct Angles {
  std::vector<double> fold, rest;
};
Angles angles(const TriMesh& m, const std::vector<int>& face_patch) {
  const surface::EdgeTable t = surface::edge_table(m);
  Angles out;
  for (size_t e = 0; e < t.edges.size(); ++e) {
    const auto [f, g] = t.edge_faces[e];
    const double a = fixtures::face_angle(m, f, g);
    (face_patch[f] != face_patch[g] ? out.fold : out.rest).push_back(a);
  }
  return out;
}
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

// A coarse remeshed sphere of radius 0.9: what the subdivision gets after smoothing.
surface::RemeshResult coarse_sphere() {
  const Embedding e = fixtures::sphere(0.9, 0.1);
  const auto edges = surface::edge_table(e.mesh);
  const auto patches = surface::fold_patches(e, edges);
  const auto lifted = surface::lift_embedding(e, edges, patches);
  return surface::isotropic_remesh(lifted.mesh, patches.face_patch, patches.edge_is_fold, edges,
                                   0.15, 3);
}

TEST(LoopSubdivision, KeepsTheSurfaceAndTheOutlineAndHalvesTheAngles) {
  const surface::RemeshResult c = coarse_sphere();
  const surface::Subdivision s = surface::loop_subdivide(c.mesh, c.face_patch);
  ASSERT_EQ(s.mesh.faces.size(), 4 * c.mesh.faces.size());
  const MeshTopology t = mesh_topology(s.mesh);
  EXPECT_TRUE(t.closed() && t.edge_manifold() && t.oriented());
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_GT(t.signed_volume, 0);
  EXPECT_TRUE(self_intersecting_pairs(s.mesh, 1).empty());

  // Fold vertices stay over the drawn circle: the old ones where they were, the new ones at
  // their edge's midpoint (a chord of the coarse fold, so just inside).
  int old_folds = 0, new_folds = 0;
  for (size_t v = 0; v < s.mesh.vertices.size(); ++v) {
    if (!s.vertex_on_fold[v]) continue;
    const double r = std::hypot(s.mesh.vertices[v][0], s.mesh.vertices[v][1]);
    if (v < c.mesh.vertices.size()) {
      ++old_folds;
      EXPECT_TRUE(c.vertex_on_fold[v]);
      EXPECT_EQ(s.mesh.vertices[v][0], c.mesh.vertices[v][0]);
      EXPECT_EQ(s.mesh.vertices[v][1], c.mesh.vertices[v][1]);
    } else {
      ++new_folds;
      EXPECT_LT(r, 0.9 + 1e-9);
      EXPECT_GT(r, 0.89);
    }
  }
  EXPECT_GT(old_folds, 30);
  EXPECT_EQ(new_folds, old_folds);  // a closed fold: as many edges as vertices

  // The angles between faces about halve, the rim's included (no crease where it was put back).
  const Angles before = angles(c.mesh, c.face_patch), after = angles(s.mesh, s.face_patch);
  EXPECT_LT(quantile(after.rest, 0.99), 0.65 * quantile(before.rest, 0.99));
  EXPECT_LT(quantile(after.fold, 0.5), 0.65 * quantile(before.fold, 0.5));
}

TEST(LoopSubdivision, TheFadeKeepsTheRimRound) {
  const surface::RemeshResult c = coarse_sphere();
  const surface::Subdivision faded = surface::loop_subdivide(c.mesh, c.face_patch, 4);
  const surface::Subdivision snapped = surface::loop_subdivide(c.mesh, c.face_patch, 0);
  // Putting the folds back alone creases the rim; fading the shift into the sheets does not.
  EXPECT_LT(quantile(angles(faded.mesh, faded.face_patch).fold, 0.5),
            0.8 * quantile(angles(snapped.mesh, snapped.face_patch).fold, 0.5));
}

TEST(LoopSubdivision, LinearSplitIsTheSafeMeshsGeometry) {
  const surface::RemeshResult c = coarse_sphere();
  TriMesh smoothed = c.mesh;
  for (Vec3& p : smoothed.vertices) p[2] *= 1.1;  // a later state, same faces
  const surface::Subdivision s = surface::loop_subdivide(smoothed, c.face_patch, 4, &c.mesh);
  ASSERT_EQ(s.linear.faces, s.mesh.faces);
  auto mid = [](const Vec3& a, const Vec3& b) {
    return Vec3{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
  };
  for (size_t f = 0; f < c.mesh.faces.size(); ++f) {
    const Tri& p = c.mesh.faces[f];
    const Tri& child = s.linear.faces[4 * f];  // corner 0, the midpoints of its two edges
    const Vec3& a = c.mesh.vertices[p[0]];
    EXPECT_EQ(s.linear.vertices[child[0]], a);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(s.linear.vertices[child[1]][k], mid(a, c.mesh.vertices[p[1]])[k], 1e-15);
      EXPECT_NEAR(s.linear.vertices[child[2]][k], mid(a, c.mesh.vertices[p[2]])[k], 1e-15);
    }
  }
  EXPECT_TRUE(self_intersecting_pairs(s.linear, 1).empty());
}

TEST(LoopSubdivision, RefusesAnOpenMesh) {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};
  try {
    surface::loop_subdivide(m, {0});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("closed mesh"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace smoothsketch
