// SPDX-License-Identifier: GPL-3.0-or-later
// The adaptive remesher and its parts: half-edge operations, the analytic lift, the remesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "smoothsketch/surface.hpp"
#include "surface/adaptive_remesh.hpp"
#include "surface/embedding_fixtures.hpp"
#include "surface/face_angles.hpp"
#include "surface/halfedge_mesh.hpp"
#include "surface/lift_surface.hpp"

namespace smoothsketch {
namespace {

std::vector<Tri> octahedron() {
  return {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
}

int euler(const surface::HalfedgeMesh& m) {
  int v = 0, f = 0;
  for (int i = 0; i < m.vertex_count(); ++i) v += m.vertex_alive(i);
  for (int i = 0; i < m.face_count(); ++i) f += m.face_alive(i);
  return v - 3 * f / 2 + f;  // closed: E = 3F / 2
}

// Neighbours the two ends of h share besides its two opposite corners, counted directly from
// their rings (independent of collapse_ok's own test).
int shared_besides_opposite(const surface::HalfedgeMesh& m, int h) {
  std::vector<int> ra, rb;
  const int c = m.origin(surface::HalfedgeMesh::prev(h)),
            d = m.origin(surface::HalfedgeMesh::prev(m.opposite(h)));
  m.ring(m.origin(h), ra);
  m.ring(m.target(h), rb);
  int others = 0;
  for (int x : ra)
    if (x != c && x != d && std::find(rb.begin(), rb.end(), x) != rb.end()) ++others;
  return others;
}

TEST(HalfedgeMesh, SplitCollapseFlipKeepAClosedSphere) {
  surface::HalfedgeMesh m(octahedron(), 6, {});
  ASSERT_EQ(m.check(), "");
  // Split every original edge once (half-edge ids move as faces are rewritten: go by ends).
  std::vector<std::array<int, 2>> edges;
  for (int h = 0; h < 24; ++h)
    if (h < m.opposite(h)) edges.push_back({m.origin(h), m.target(h)});
  for (auto [a, b] : edges) m.split(m.find_halfedge(a, b));
  EXPECT_EQ(m.check(), "");
  EXPECT_EQ(euler(m), 2);
  EXPECT_EQ(m.vertex_count(), 18);
  int flipped = 0, collapsed = 0;
  for (int h = 0; h < 3 * m.face_count() && flipped < 3; ++h)
    if (m.face_alive(h / 3) && m.flip_ok(h)) {
      m.flip(h);
      ++flipped;
    }
  EXPECT_EQ(flipped, 3);
  EXPECT_EQ(m.check(), "");
  for (int h = 0; h < 3 * m.face_count() && collapsed < 3; ++h)
    if (m.face_alive(h / 3) && m.collapse_ok(h)) {
      m.collapse(h);
      ++collapsed;
    }
  EXPECT_EQ(collapsed, 3);
  EXPECT_EQ(m.check(), "");
  EXPECT_EQ(euler(m), 2);
}

// The link condition, checked independently: on a refined, flipped octahedron, every edge whose
// ends share other neighbours than the two opposite corners is refused, and every accepted
// collapse leaves a valid closed mesh.
TEST(HalfedgeMesh, CollapseFollowsTheLinkCondition) {
  surface::HalfedgeMesh base(octahedron(), 6, {});
  std::vector<std::array<int, 2>> edges;
  for (int h = 0; h < 24; ++h)
    if (h < base.opposite(h)) edges.push_back({base.origin(h), base.target(h)});
  for (auto [a, b] : edges) base.split(base.find_halfedge(a, b));
  for (int h = 0, n = 0; h < 3 * base.face_count() && n < 6; h += 5)
    if (base.face_alive(h / 3) && base.flip_ok(h)) {
      base.flip(h);
      ++n;
    }
  ASSERT_EQ(base.check(), "");
  int refused_by_link = 0, accepted = 0;
  for (int h = 0; h < 3 * base.face_count(); ++h) {
    if (shared_besides_opposite(base, h) > 0) {
      EXPECT_FALSE(base.collapse_ok(h));
      ++refused_by_link;
    } else if (base.collapse_ok(h)) {
      surface::HalfedgeMesh m = base;
      m.collapse(h);
      EXPECT_EQ(m.check(), "");
      EXPECT_EQ(euler(m), 2);
      ++accepted;
    }
  }
  EXPECT_GT(refused_by_link, 0);
  EXPECT_GT(accepted, 0);
}

TEST(HalfedgeMesh, RejectsAThirdFaceOnAnEdge) {
  // Two tetrahedra sharing edge 0-1 plus a third face on it.
  std::vector<Tri> faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                            {0, 1, 4}, {1, 0, 5}, {0, 4, 5}, {1, 5, 4}};
  EXPECT_THROW(surface::HalfedgeMesh(faces, 6, {}), Error);
}

// Valence-3 corners: the guards that keep c and d (and the ends of a flip) at three edges.
TEST(HalfedgeMesh, RefusesCollapsesAndFlipsThatWouldDegenerateATetrahedron) {
  surface::HalfedgeMesh m({{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}, 4, {});
  ASSERT_EQ(m.check(), "");
  for (int h = 0; h < 12; ++h) {
    EXPECT_FALSE(m.collapse_ok(h));  // two triangles glued back to back
    EXPECT_FALSE(m.flip_ok(h));      // the new edge exists already
  }
}

TEST(HalfedgeMesh, RejectsAnOpenMesh) {
  std::vector<Tri> open = octahedron();
  open.pop_back();
  EXPECT_THROW(surface::HalfedgeMesh(open, 6, {}), Error);
}

TEST(HalfedgeMesh, RejectsAFlippedFaceAndAVertexJoiningTwoFans) {
  std::vector<Tri> flipped = octahedron();
  std::swap(flipped[0][0], flipped[0][1]);
  EXPECT_THROW(surface::HalfedgeMesh(flipped, 6, {}), Error);
  // Two octahedra sharing vertex 0 (the second one's vertices 6..10): closed, but 0 has two fans.
  std::vector<Tri> two = octahedron();
  for (Tri t : octahedron()) {
    for (int& v : t) v = v == 0 ? 0 : v + 5;
    two.push_back(t);
  }
  EXPECT_THROW(surface::HalfedgeMesh(two, 11, {}), Error);
}

// Apexes of valence 80 (b's ring does not fit collapse_ok's stack buffer) down to a
// triangular bipyramid, one equator collapse at a time: the link condition, checked
// independently on every half-edge, and the kept valences (check()) stay right.
TEST(HalfedgeMesh, LinkConditionAndValencesRoundHighValenceVertices) {
  const int n = 80;
  std::vector<Tri> faces;
  for (int i = 0; i < n; ++i) {
    const int a = 2 + i, b = 2 + (i + 1) % n;
    faces.push_back({0, a, b});  // top apex 0
    faces.push_back({1, b, a});  // bottom apex 1
  }
  surface::HalfedgeMesh m(faces, n + 2, {});
  ASSERT_EQ(m.check(), "");
  EXPECT_EQ(m.valence(0), n);
  EXPECT_EQ(m.valence(2), 4);
  int accepted = 0, refused = 0, equator = n;
  for (bool collapsed = true; collapsed;) {
    int along_equator = -1;
    for (int h = 0; h < 3 * m.face_count(); ++h) {
      if (!m.face_alive(h / 3)) continue;
      const int a = m.origin(h), b = m.target(h);
      const int c = m.origin(surface::HalfedgeMesh::prev(h)),
                d = m.origin(surface::HalfedgeMesh::prev(m.opposite(h)));
      const bool ok = shared_besides_opposite(m, h) == 0 && m.valence(c) > 3 && m.valence(d) > 3;
      ASSERT_EQ(m.collapse_ok(h), ok)
          << "half-edge " << h << " with " << equator << " on the equator";
      ++(ok ? accepted : refused);
      if (ok && a > 1 && b > 1 && along_equator < 0) along_equator = h;
    }
    collapsed = along_equator >= 0;
    if (collapsed) {
      m.collapse(along_equator);
      --equator;
      ASSERT_EQ(m.check(), "");  // includes every kept valence against its fan
      EXPECT_EQ(euler(m), 2);
      EXPECT_EQ(m.valence(0), equator);
    }
  }
  EXPECT_EQ(equator, 3);
  EXPECT_GT(accepted, 0);
  EXPECT_GT(refused, 0);
}

struct LiftedSphere {
  Embedding e = fixtures::sphere(0.9, 0.05);
  surface::EdgeTable edges = surface::edge_table(e.mesh);
  surface::Patches patches = surface::fold_patches(e, edges);
  surface::LiftResult lift = surface::lift_embedding(e, edges, patches);
};

TEST(LiftSurface, ProjectsOntoTheRoundLiftIncludingItsSteepRim) {
  const LiftedSphere s;
  const surface::LiftSurface ls(s.lift.mesh, s.lift, s.patches, s.edges, 1.0);
  const double r0 = 0.9;
  int checked = 0, samples = 0;
  for (size_t f = 0; f < s.lift.mesh.faces.size(); f += 7) {
    ++samples;
    const surface::SurfacePoint start = ls.at_corner(static_cast<int>(f), 0);
    const Vec3 p = ls.position(start);
    // A goal off the surface along its normal, near the rim too: projection comes back to it.
    const Vec3 n = ls.normal(start);
    const Vec3 goal{p[0] + 0.02 * n[0], p[1] + 0.02 * n[1], p[2] + 0.02 * n[2]};
    bool inside = false;
    const surface::SurfacePoint q = ls.project(start, goal, &inside);
    if (!inside) {
      // Only next to the rim may the goal lie past the fold (its nearest point on the other sheet).
      EXPECT_GT(std::hypot(p[0], p[1]), r0 - 0.03) << "face " << f;
      continue;
    }
    const Vec3 x = ls.position(q);
    EXPECT_LT(std::hypot(x[0] - p[0], x[1] - p[1], x[2] - p[2]), 0.01) << "face " << f;
    // The lift of a disc of radius 0.9 at inflation 1 is the sphere of radius 0.9 (to the
    // embedding's resolution).
    EXPECT_NEAR(std::hypot(x[0], x[1], x[2]), r0, 0.03);
    // The position and normal handed back with the point are the surface's there.
    surface::LiftSurface::Sample at;
    ls.project(start, goal, &inside, &at);
    const Vec3 n_q = ls.normal(q);
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(at.position[k], x[k]);
      EXPECT_DOUBLE_EQ(at.normal[k], n_q[k]);
    }
    ++checked;
  }
  EXPECT_GT(checked, samples * 8 / 10);
}

// Per-edge angle between face normals, in degrees.
std::vector<double> dihedral_angles(const TriMesh& m) {
  const surface::EdgeTable t = surface::edge_table(m);
  std::vector<double> out;
  for (const auto& ef : t.edge_faces) out.push_back(fixtures::face_angle(m, ef[0], ef[1]));
  return out;
}

// The lifted sphere remeshed at one target everywhere, checked closed, embedded, genus 0.
surface::RemeshResult remesh_sphere(const LiftedSphere& s, double target) {
  const surface::LiftSurface ls(s.lift.mesh, s.lift, s.patches, s.edges, 1.0);
  auto r = surface::adaptive_remesh(s.lift.mesh, ls, s.patches, s.edges,
                                    std::vector<double>(s.lift.mesh.vertices.size(), target));
  const MeshTopology t = mesh_topology(r.mesh);
  EXPECT_TRUE(t.closed() && t.edge_manifold() && t.oriented());
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(self_intersecting_pairs(r.mesh, 10).size(), 0u);
  return r;
}

TEST(AdaptiveRemesh, SphereComesOutIsotropicWithItsFoldInPlace) {
  const double target = 0.03;  // below 0.05 / (4/3): the fold's edges are split too
  const auto r = remesh_sphere(LiftedSphere{}, target);
  // Faces of edge ~target over the sphere's area, within a factor of two.
  const double expected = 4 * M_PI * 0.81 / (std::sqrt(3.0) / 4 * target * target);
  EXPECT_GT(static_cast<double>(r.mesh.faces.size()), 0.5 * expected);
  EXPECT_LT(static_cast<double>(r.mesh.faces.size()), 2.0 * expected);
  std::vector<double> d = dihedral_angles(r.mesh);
  std::sort(d.begin(), d.end());
  EXPECT_LT(d[d.size() * 99 / 100], 6.0);  // 0.03 / 0.9 rad is 1.9 degrees per edge
  EXPECT_LT(d.back(), 25.0);
  int folds = 0;
  for (size_t v = 0; v < r.mesh.vertices.size(); ++v) {
    const Vec3& p = r.mesh.vertices[v];
    EXPECT_NEAR(std::hypot(p[0], p[1], p[2]), 0.9, 0.03);
    if (r.vertex_on_fold[v]) {
      // On the outline's polygon (chords of 0.05 on the circle of 0.9: sagitta 3.5e-4).
      const double rr = std::hypot(p[0], p[1]);
      EXPECT_LE(rr, 0.9 + 1e-9);
      EXPECT_GE(rr, 0.9 - 4e-4);
      ++folds;
    }
  }
  EXPECT_GE(folds, 2 * 113);  // each of the 113 fold edges split (0.05 > 4/3 x 0.03)
}

// A target coarser than the outline's spacing: fold vertices go where the fold runs straight
// (the outline is a circle, turning 3.2 degrees per 0.05 edge), so the fold ends near the
// target instead of leaving fans of slivers at the rim; what stays is on the outline.
TEST(AdaptiveRemesh, CoarsensTheFoldAlongTheOutline) {
  const auto r = remesh_sphere(LiftedSphere{}, 0.15);
  int folds = 0;
  for (size_t v = 0; v < r.mesh.vertices.size(); ++v)
    if (r.vertex_on_fold[v]) {
      EXPECT_NEAR(std::hypot(r.mesh.vertices[v][0], r.mesh.vertices[v][1]), 0.9, 1e-9);
      EXPECT_NEAR(r.mesh.vertices[v][2], 0.0, 1e-9);
      ++folds;
    }
  // 113 fold vertices before; the circumference over the target is 38.
  EXPECT_LT(folds, 80);
  EXPECT_GT(folds, 25);
  std::vector<double> d = dihedral_angles(r.mesh);
  std::sort(d.begin(), d.end());
  EXPECT_LT(d.back(), 30.0);  // 0.15 / 0.9 rad is 9.5 degrees per edge
}

// Smoothing a sphere whose fold vertices have more neighbours on one sheet than the other:
// the outline stays at the depth between the sheets (the plain neighbour average pulls each
// such vertex toward its busier side, a zigzag in depth along the rim).
TEST(Taubin, KeepsTheOutlineBetweenItsTwoSheets) {
  const auto r = remesh_sphere(LiftedSphere{}, 0.15);
  surface::MoveMask mask = surface::MoveMask::all(r.mesh.vertices.size());
  for (size_t v = 0; v < r.mesh.vertices.size(); ++v)
    if (r.vertex_on_fold[v]) mask.free[v] = {false, false, true};
  const surface::EdgeTable t = surface::edge_table(r.mesh);
  int unbalanced = 0;
  for (size_t v = 0; v < r.mesh.vertices.size(); ++v) {
    if (!r.vertex_on_fold[v]) continue;
    int above = 0, below = 0;
    for (const auto& e : t.edges)
      if (e[0] == static_cast<int>(v) || e[1] == static_cast<int>(v)) {
        const int w = e[0] == static_cast<int>(v) ? e[1] : e[0];
        if (!r.vertex_on_fold[w]) (r.mesh.vertices[w][2] > 0 ? above : below)++;
      }
    unbalanced += above != below;
  }
  ASSERT_GT(unbalanced, 5);  // the case this is about
  auto rim_depth = [&](const TriMesh& m) {
    double worst = 0;
    for (size_t v = 0; v < m.vertices.size(); ++v)
      if (r.vertex_on_fold[v]) worst = std::max(worst, std::abs(m.vertices[v][2]));
    return worst;
  };
  TriMesh plain = r.mesh, balanced = r.mesh;
  surface::taubin_smooth(plain, mask, 10);
  mask.fold = r.vertex_on_fold;
  surface::taubin_smooth(balanced, mask, 10);
  EXPECT_LT(rim_depth(balanced), 0.02);
  EXPECT_LT(rim_depth(balanced), 0.5 * rim_depth(plain));
}

TEST(AdaptiveRemesh, DefaultChainWithItKeepsTopologyAndOrder) {
  SurfaceOptions o;
  o.remesher = Remesher::Adaptive;
  SurfaceReport rep;
  const TriMesh torus = smooth_surface(fixtures::front_torus(), o, &rep);
  EXPECT_FALSE(rep.remesh_failed);
  EXPECT_FALSE(rep.fell_back);
  EXPECT_GT(rep.remesh_splits, 0);
  MeshTopology t = mesh_topology(torus);
  EXPECT_TRUE(t.closed() && t.edge_manifold() && t.oriented());
  EXPECT_EQ(t.genus, 1);
  EXPECT_EQ(self_intersecting_pairs(torus, 10).size(), 0u);
  const TriMesh stacked = smooth_surface(fixtures::stacked_spheres(), o, &rep);
  EXPECT_FALSE(rep.remesh_failed);
  EXPECT_FALSE(rep.fell_back);
  EXPECT_GT(rep.remesh_splits, 0);
  t = mesh_topology(stacked);
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(self_intersecting_pairs(stacked, 10).size(), 0u);
}

}  // namespace
}  // namespace smoothsketch
