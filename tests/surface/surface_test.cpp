// SPDX-License-Identifier: GPL-3.0-or-later
// The surface stage on hand-built embeddings: topology, silhouette, roundness, embeddedness.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "smoothsketch/error.hpp"
#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "smoothsketch/surface.hpp"
#include "surface/embedding_fixtures.hpp"
#include "surface/stacked_lift.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {
namespace {

struct Extent {
  double rmax = 0, zmin = 1e9, zmax = -1e9;
};
Extent extent(const TriMesh& m) {
  Extent e;
  for (const Vec3& v : m.vertices) {
    e.rmax = std::max(e.rmax, std::hypot(v[0], v[1]));
    e.zmin = std::min(e.zmin, v[2]);
    e.zmax = std::max(e.zmax, v[2]);
  }
  return e;
}

void expect_closed_embedded(const TriMesh& m, int components, int genus) {
  const MeshTopology t = mesh_topology(m);
  EXPECT_TRUE(t.closed());
  EXPECT_TRUE(t.edge_manifold());
  EXPECT_TRUE(t.oriented());
  EXPECT_GT(t.signed_volume, 0);
  EXPECT_EQ(t.components, components);
  EXPECT_EQ(t.genus, genus);
  EXPECT_EQ(self_intersecting_pairs(m, 10).size(), 0u);
}

TEST(Lift, DiskBecomesSphere) {
  const Embedding e = fixtures::sphere(0.9, 0.05);
  const auto edges = surface::edge_table(e.mesh);
  const auto patches = surface::fold_patches(e, edges);
  EXPECT_EQ(patches.count, 2);
  const auto lifted = surface::lift_embedding(e, edges, patches);
  EXPECT_EQ(lifted.max_order_violation, 0);
  // z = sqrt(r^2 - rho^2) up to discretisation.
  double worst = 0;
  for (size_t v = 0; v < e.mesh.vertices.size(); ++v) {
    const Vec3& p = lifted.mesh.vertices[v];
    EXPECT_EQ(p[0], e.mesh.vertices[v][0]);
    EXPECT_EQ(p[1], e.mesh.vertices[v][1]);
    worst = std::max(worst, std::abs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 0.9));
  }
  EXPECT_LT(worst, 0.05);
  expect_closed_embedded(lifted.mesh, 1, 0);
}

// The lift's radius of curvature: a sphere's is its radius; the front torus's tube (half
// the ring's width, 0.275) bends tighter than its patch radius would say, and the estimate
// sees it.
TEST(Lift, CurvatureRadiusMatchesTheShape) {
  auto radii = [](const Embedding& e) {
    const auto edges = surface::edge_table(e.mesh);
    const auto patches = surface::fold_patches(e, edges);
    const auto lift = surface::lift_embedding(e, edges, patches);
    std::vector<double> r;
    for (double x : surface::curvature_radius(lift.mesh, edges, patches))
      if (x < 1e300) r.push_back(x);
    std::sort(r.begin(), r.end());
    return r;
  };
  const auto sphere = radii(fixtures::sphere(0.9, 0.05));
  ASSERT_GT(sphere.size(), 500u);
  EXPECT_NEAR(sphere[sphere.size() / 2], 0.9, 0.15);
  EXPECT_GT(sphere[sphere.size() / 20], 0.6);
  const auto torus = radii(fixtures::front_torus());
  ASSERT_GT(torus.size(), 200u);
  EXPECT_NEAR(torus[torus.size() / 2], 0.275, 0.08);
}

TEST(Lift, StackedSpheresKeepDepthOrder) {
  const Embedding e = fixtures::stacked_spheres();
  const auto edges = surface::edge_table(e.mesh);
  const auto patches = surface::fold_patches(e, edges);
  EXPECT_EQ(patches.count, 4);
  const auto lifted = surface::lift_embedding(e, edges, patches);
  EXPECT_LT(lifted.max_order_violation, 1e-3);
  EXPECT_GT(lifted.rounds, 0);  // the small sphere had to be pushed forward
  expect_closed_embedded(lifted.mesh, 2, 0);
}

TEST(SmoothSurface, SphereIsRoundAndKeepsItsOutline) {
  SurfaceReport rep;
  const TriMesh m = smooth_surface(fixtures::sphere(0.9, 0.05), {}, &rep);
  expect_closed_embedded(m, 1, 0);
  EXPECT_FALSE(rep.fell_back);
  const Extent x = extent(m);
  EXPECT_NEAR(x.rmax, 0.9, 1e-9);  // fold vertices keep x, y: nothing leaves the outline
  EXPECT_NEAR(x.zmax - x.zmin, 1.8, 0.15);
}

TEST(SmoothSurface, FrontTorusIsATube) {
  const TriMesh m = smooth_surface(fixtures::front_torus());
  expect_closed_embedded(m, 1, 1);
  const Extent x = extent(m);
  // tube width 0.55: depth extent comparable (a round tube, not a pancake).
  EXPECT_GT(x.zmax - x.zmin, 0.4);
  EXPECT_LT(x.zmax - x.zmin, 1.2);
}

TEST(SmoothSurface, SmallSphereInFrontOfBigOne) {
  SurfaceReport rep;
  const TriMesh m = smooth_surface(fixtures::stacked_spheres(), {}, &rep);
  expect_closed_embedded(m, 2, 0);
  EXPECT_LT(rep.max_order_violation, 1e-3);
}

TEST(Taubin, ReducesNoiseWithoutShrinking) {
  Embedding e = fixtures::sphere(0.9, 0.08);
  const auto edges = surface::edge_table(e.mesh);
  const auto patches = surface::fold_patches(e, edges);
  const TriMesh clean = surface::lift_embedding(e, edges, patches).mesh;
  TriMesh noisy = clean;
  unsigned s = 1;
  for (size_t v = 0; v < noisy.vertices.size(); ++v) {
    s = s * 1103515245u + 12345u;
    if (!patches.vertex_on_fold[v]) noisy.vertices[v][2] += 0.02 * ((s >> 8) % 1000 / 500.0 - 1.0);
  }
  surface::MoveMask mask = surface::MoveMask::all(clean.vertices.size());
  for (size_t v = 0; v < clean.vertices.size(); ++v)
    if (patches.vertex_on_fold[v]) mask.free[v] = {false, false, true};
  TriMesh a = clean, b = noisy;
  surface::taubin_smooth(a, mask, 10);
  surface::taubin_smooth(b, mask, 10);
  // The noise left after smoothing (compared with the smoothed clean mesh) is much smaller.
  double before = 0, after = 0;
  for (size_t v = 0; v < clean.vertices.size(); ++v) {
    before += std::abs(noisy.vertices[v][2] - clean.vertices[v][2]);
    after += std::abs(b.vertices[v][2] - a.vertices[v][2]);
  }
  EXPECT_LT(after, 0.5 * before);
  // lambda/mu hardly shrinks: the volume stays within 5%.
  const double v0 = mesh_topology(clean).signed_volume;
  EXPECT_NEAR(mesh_topology(a).signed_volume, v0, 0.05 * v0);
  expect_closed_embedded(a, 1, 0);
}

TEST(Anisotropic, ReducesNoise) {
  Embedding e = fixtures::sphere(0.9, 0.08);
  const auto edges = surface::edge_table(e.mesh);
  TriMesh m = surface::lift_embedding(e, edges, surface::fold_patches(e, edges)).mesh;
  unsigned s = 7;
  for (Vec3& v : m.vertices) {
    s = s * 1103515245u + 12345u;
    v[2] += 0.02 * ((s >> 8) % 1000 / 500.0 - 1.0);
  }
  auto roughness = [](const TriMesh& x) {
    double r = 0;
    for (const Vec3& v : x.vertices)
      r += std::abs(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) - 0.9);
    return r / x.vertices.size();
  };
  const double before = roughness(m);
  surface::anisotropic_smooth(m, surface::MoveMask::all(m.vertices.size()), 3);
  EXPECT_LT(roughness(m), 0.8 * before);
}

TEST(MassSpring, InflatesAFlatMeshWithFoldsZOnly) {
  Embedding e = fixtures::sphere(0.9, 0.1);
  for (size_t v = 0; v < e.mesh.vertices.size(); ++v)
    e.mesh.vertices[v][2] = e.vertex_on_fold[v] ? 0 : e.mesh.vertices[v][2] * 0.1;
  // z only everywhere: each sheet stays a graph over its face, so the balloon cannot bulge
  // past its outline.
  surface::MoveMask mask{
      std::vector<std::array<bool, 3>>(e.mesh.vertices.size(), {false, false, true}), {}};
  const double before = extent(e.mesh).zmax - extent(e.mesh).zmin;
  TriMesh m = e.mesh;
  const int steps = surface::mass_spring_inflate(m, mask, {});
  EXPECT_GT(steps, 0);
  EXPECT_LE(steps, 200);
  EXPECT_GT(extent(m).zmax - extent(m).zmin, 3 * before);
  EXPECT_NEAR(extent(m).rmax, 0.9, 1e-9);  // folds moved in z only
  expect_closed_embedded(m, 1, 0);
}

// The default chain's use: at the pressure that balances the mesh as it is, a sphere with a
// flattened front swells back toward round, the outline stays where it was drawn.
TEST(MassSpring, EquilibriumPressureEvensOutAFlattenedSphere) {
  const Embedding e = fixtures::sphere(0.9, 0.05);
  const auto edges = surface::edge_table(e.mesh);
  const auto patches = surface::fold_patches(e, edges);
  TriMesh m = surface::lift_embedding(e, edges, patches).mesh;
  for (Vec3& v : m.vertices)
    if (v[2] > 0) v[2] *= 0.6;
  surface::MoveMask mask = surface::MoveMask::all(m.vertices.size());
  for (size_t v = 0; v < m.vertices.size(); ++v)
    if (patches.vertex_on_fold[v]) mask.free[v] = {false, false, true};
  surface::InflateOptions io;
  io.pressure = surface::equilibrium_pressure(m, mask, true);
  io.max_steps = 1000;
  io.keep_outline = true;
  io.gas_law = true;
  EXPECT_GT(io.pressure, 0);
  const Extent before = extent(m);
  const int steps = surface::mass_spring_inflate(m, mask, io);
  EXPECT_GT(steps, 0);
  EXPECT_LT(steps, 1000);  // converged: the largest move fell below tol x the mean edge
  const Extent after = extent(m);
  EXPECT_GT(after.zmax, before.zmax + 0.1);  // the flat front swelled
  EXPECT_LT(std::abs(after.zmax + after.zmin),
            0.8 * std::abs(before.zmax + before.zmin));                    // more symmetric
  EXPECT_LT(after.zmax - after.zmin, 1.25 * (before.zmax - before.zmin));  // and did not run away
  EXPECT_LT(after.rmax, 0.9 + 0.005);  // nothing bulged past the outline
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    if (patches.vertex_on_fold[v]) {
      EXPECT_NEAR(std::hypot(m.vertices[v][0], m.vertices[v][1]), 0.9, 1e-9);
    }
  }
  expect_closed_embedded(m, 1, 0);
}

TEST(MassSpring, StopsAtTheDeadline) {
  TriMesh m = fixtures::sphere(0.9, 0.1).mesh;
  surface::InflateOptions io;
  io.deadline = Deadline(0.0);  // already expired
  EXPECT_THROW(surface::mass_spring_inflate(m, surface::MoveMask::all(m.vertices.size()), io),
               LimitError);
}

TEST(Remesh, KeepsFoldsAndTopology) {
  Embedding e = fixtures::sphere(0.9, 0.05);
  const auto edges = surface::edge_table(e.mesh);
  const auto patches = surface::fold_patches(e, edges);
  const auto lifted = surface::lift_embedding(e, edges, patches);
  const auto r = surface::isotropic_remesh(lifted.mesh, patches.face_patch, patches.edge_is_fold,
                                           edges, 0.03, 3);
  expect_closed_embedded(r.mesh, 1, 0);
  int folds = 0;
  for (size_t v = 0; v < r.mesh.vertices.size(); ++v)
    if (r.vertex_on_fold[v]) {
      ++folds;
      EXPECT_NEAR(std::hypot(r.mesh.vertices[v][0], r.mesh.vertices[v][1]), 0.9, 0.01);
    }
  EXPECT_GE(folds, 113);  // every original fold vertex survives (2 pi 0.9 / 0.05)
}

}  // namespace
}  // namespace smoothsketch

namespace smoothsketch {
namespace {

// Sum over edges of the squared difference between a vertex's base and its neighbours' mean:
// the kinks the order-keeping smoothing is there to relax.
double roughness(const std::vector<double>& base, const surface::EdgeTable& t) {
  std::vector<double> sum(base.size(), 0.0), n(base.size(), 0.0);
  for (const auto& e : t.edges)
    for (int k = 0; k < 2; ++k) {
      sum[e[k]] += base[e[1 - k]];
      n[e[k]] += 1;
    }
  double r = 0;
  for (size_t v = 0; v < base.size(); ++v)
    if (n[v] > 0) r += std::pow(base[v] - sum[v] / n[v], 2);
  return r;
}

TEST(OrderByEmbedding, SmoothedBaseKeepsEveryStackInOrder) {
  const fixtures::StackedLift s;
  const auto& e = s.e;
  const auto& u = s.u;
  const auto& edges = s.edges;
  const auto raw = surface::lift_by_embedding_order(e, edges, u, 1.0, 0.05, 60, 0);
  const auto smooth = surface::lift_by_embedding_order(e, edges, u, 1.0, 0.05, 60, 100);
  EXPECT_EQ(raw.max_order_violation, 0);
  EXPECT_EQ(smooth.max_order_violation, 0);
  EXPECT_LT(roughness(smooth.base, edges), 0.5 * roughness(raw.base, edges));
  EXPECT_GT(fixtures::expect_embedding_order(e, smooth.mesh), 0);
  expect_closed_embedded(smooth.mesh, 2, 0);
}

TEST(Remesh, PerFaceTargetsGradeTheMesh) {
  Embedding e = fixtures::sphere(0.9, 0.05);
  const auto edges = surface::edge_table(e.mesh);
  const auto patches = surface::fold_patches(e, edges);
  const auto lifted = surface::lift_embedding(e, edges, patches);
  // Finer on the left half of the drawing.
  std::vector<double> target(e.mesh.faces.size(), 0.08);
  for (size_t f = 0; f < e.mesh.faces.size(); ++f)
    if (e.mesh.vertices[e.mesh.faces[f][0]][0] < 0) target[f] = 0.04;
  const auto r = surface::isotropic_remesh(lifted.mesh, patches.face_patch, patches.edge_is_fold,
                                           edges, target, 2);
  expect_closed_embedded(r.mesh, 1, 0);
  double left = 0, right = 0;
  int nl = 0, nr = 0;
  for (const auto& ed : surface::edge_table(r.mesh).edges) {
    const Vec3 &a = r.mesh.vertices[ed[0]], &b = r.mesh.vertices[ed[1]];
    const double len =
        std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
    if (a[0] < -0.3 && b[0] < -0.3) {
      left += len;
      ++nl;
    }
    if (a[0] > 0.3 && b[0] > 0.3) {
      right += len;
      ++nr;
    }
  }
  ASSERT_GT(nl, 0);
  ASSERT_GT(nr, 0);
  EXPECT_LT(left / nl, 0.75 * (right / nr));
}

TEST(SmoothSurface, StackedDrawingTakesTheEmbeddingOrderAndStaysEmbedded) {
  SurfaceReport rep;
  const TriMesh m = smooth_surface(fixtures::stacked_spheres(), {}, &rep);
  EXPECT_TRUE(rep.used_embedding_order);
  EXPECT_FALSE(rep.remesh_failed);
  EXPECT_EQ(rep.max_order_violation, 0);
  expect_closed_embedded(m, 2, 0);
}

}  // namespace
}  // namespace smoothsketch
