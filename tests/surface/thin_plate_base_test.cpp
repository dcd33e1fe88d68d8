// SPDX-License-Identifier: GPL-3.0-or-later
// The thin-plate base under the order constraints: exact where held, smooth (no crease where
// a front sheet clears a body behind it), and smoother than the umbrella relaxation it replaces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "smoothsketch/self_intersections.hpp"
#include "surface/embedding_fixtures.hpp"
#include "surface/stacked_lift.hpp"
#include "surface/surface_steps.hpp"
#include "surface/thin_plate_base.hpp"

namespace smoothsketch {
namespace {

// Planar gradient of a per-vertex field over one face (linear interpolation in x, y).
std::array<double, 2> face_gradient(const TriMesh& m, const Tri& t, const std::vector<double>& f) {
  const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
  const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
  const double det = ux * vy - uy * vx;
  const double du = f[t[1]] - f[t[0]], dv = f[t[2]] - f[t[0]];
  return {(du * vy - dv * uy) / det, (dv * ux - du * vx) / det};
}

// The largest jump of the base's gradient across an edge away from the folds (across a fold
// the sheet turns back, so its gradient may jump there): a crease shows as one big jump.
double largest_gradient_jump(const TriMesh& m, const surface::EdgeTable& t,
                             const surface::Patches& p, const std::vector<double>& base) {
  double worst = 0;
  for (size_t i = 0; i < t.edges.size(); ++i) {
    const auto [f, g] = t.edge_faces[i];
    if (g < 0 || p.vertex_on_fold[t.edges[i][0]] || p.vertex_on_fold[t.edges[i][1]]) continue;
    const auto a = face_gradient(m, m.faces[f], base), b = face_gradient(m, m.faces[g], base);
    worst = std::max(worst, std::hypot(a[0] - b[0], a[1] - b[1]));
  }
  return worst;
}

TEST(OrderByEmbedding, ThinPlateBaseKeepsEveryStackInOrderWithoutACrease) {
  // A small sphere in front of a big one: inside the small one's outline the big one's front
  // sheet must stay behind it, and the base bends there.
  const fixtures::StackedLift s;
  const auto& e = s.e;
  const auto& u = s.u;
  const auto& edges = s.edges;
  const auto& patches = s.patches;
  double umax = 0;
  for (double h : u.height) umax = std::max(umax, std::abs(h));
  const double gap = 0.2 * umax;
  surface::EmbeddingOrderOptions umbrella_options;
  umbrella_options.smoothing_iterations = 100;
  surface::EmbeddingOrderOptions thin_options;
  thin_options.thin_plate = true;
  const auto umbrella = surface::lift_by_embedding_order(e, edges, u, umax, gap, umbrella_options);
  const auto thin = surface::lift_by_embedding_order(e, edges, u, umax, gap, thin_options);
  EXPECT_EQ(thin.max_order_violation, 0);
  EXPECT_GT(fixtures::expect_embedding_order(e, thin.mesh), 100);
  // Kept with the full inflation (alpha = 1): the base alone did the ordering.
  for (size_t v = 0; v < u.height.size(); ++v) ASSERT_DOUBLE_EQ(thin.height[v], u.height[v]) << v;
  // The umbrella base has a crease along the small sphere's outline on the big front sheet;
  // the thin-plate base bends smoothly (measured: 0.086 against 0.81).
  const double jump_umbrella = largest_gradient_jump(e.mesh, edges, patches, umbrella.base);
  const double jump_thin = largest_gradient_jump(e.mesh, edges, patches, thin.base);
  EXPECT_LT(jump_thin, 0.25 * jump_umbrella) << jump_thin << " vs " << jump_umbrella;
  EXPECT_EQ(self_intersecting_pairs(thin.mesh, 10).size(), 0u);
}

// A planar grid of n x n points over [0, 1]^2.
TriMesh grid(int n) {
  TriMesh m;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m.vertices.push_back({i / (n - 1.0), j / (n - 1.0), 0.0});
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      m.faces.push_back({a, b, d});
      m.faces.push_back({a, d, c});
    }
  return m;
}

TEST(ThinPlateBase, HoldsViolatedBoundsExactlyAndLeavesSatisfiedOnesFree) {
  const int n = 21;
  const TriMesh m = grid(n);
  const auto edges = surface::edge_table(m);
  const std::vector<double> flat(m.vertices.size(), 0.0);
  const int centre = (n / 2) * n + n / 2, corner = 0, side = n - 1;
  // Centre at least 0.3 above the corner (violated at the start); side at most 5 above the
  // corner (the bound side - corner >= -5 holds everywhere nearby).
  const std::vector<surface::PairBound> bounds{{centre, corner, 0.3}, {side, corner, -5.0}};
  surface::ThinPlateBaseStats st;
  const auto b = surface::thin_plate_base(m, edges, flat, bounds, {}, &st);
  EXPECT_NEAR(b[centre] - b[corner], 0.3, 1e-9);
  EXPECT_EQ(st.active, 1);
  EXPECT_LE(st.worst_violation, 1e-9);
  // Smooth: no vertex sticks out of its neighbours' mean by more than a small fraction of the
  // lift (a penalty held only at one vertex would make a spike there).
  std::vector<double> sum(b.size(), 0.0), cnt(b.size(), 0.0);
  for (const auto& e : edges.edges)
    for (int k = 0; k < 2; ++k) {
      sum[e[k]] += b[e[1 - k]];
      cnt[e[k]] += 1;
    }
  for (size_t v = 0; v < b.size(); ++v) {
    if (cnt[v] == 6) {
      EXPECT_LT(std::abs(b[v] - sum[v] / cnt[v]), 0.02) << v;
    }
  }
  // No bound to hold: the pull keeps a constant start base as it is.
  const std::vector<double> level(m.vertices.size(), 0.7);
  const auto free_base = surface::thin_plate_base(m, edges, level, {{side, corner, -5.0}});
  for (double x : free_base) EXPECT_NEAR(x, 0.7, 1e-9);
}

}  // namespace
}  // namespace smoothsketch
