// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's own surface chain (section 6), for reproducing it: from the topological
// embedding itself, isotropic remeshing (Kobbelt et al. 2000, CGAL's), ten Taubin lambda/mu
// steps, mass-spring inflation at a constant pressure relaxed to its balance, optional
// anisotropic smoothing; visible contour vertices move in z only. Nothing keeps the sheets
// apart: like the paper's, the result may intersect itself (the report counts where).
#include "paper_surface.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "paper_inflation.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// Remeshing target in the normalized frame (drawing fitted in [-1, 1]^2), over the resolution.
constexpr double kPaperTarget = 0.04;
constexpr int kPaperRemeshIterations = 3;
// A vertex this far past the drawn outline (over the remeshing target) has left it.
constexpr double kOutlineMargin = 0.5;
}  // namespace

TriMesh paper_surface(const Embedding& e, const SurfaceOptions& o, SurfaceReport& rep) {
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  auto ms = [&] {
    const double d = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    t0 = Clock::now();
    return d;
  };
  const EdgeTable edges = edge_table(e.mesh);
  const Patches patches = fold_patches(e, edges);
  rep.patches = patches.count;
  rep.used_embedding_order = true;
  rep.stage_ms["order"] = ms();
  RemeshResult rm =
      isotropic_remesh(e.mesh, patches.face_patch, patches.edge_is_fold, edges,
                       kPaperTarget / std::max(o.resolution, 0.1), kPaperRemeshIterations);
  rep.stage_ms["remesh"] = ms();
  o.deadline.check("the surface stage's remeshing");
  TriMesh m = rm.mesh;
  const MoveMask mask =
      folds_z_only(rm.vertex_on_fold,
                   hidden_fold_vertices(e, edges, patches, e.mesh, rm.mesh, rm.vertex_on_fold));
  const NeighbourAverage avg = neighbour_average(m, edge_table(m), mask);
  const int iters = static_cast<int>(std::lround(10 * o.smoothing));
  if (iters > 0) taubin_smooth(m, mask, avg, iters);
  const double target = kPaperTarget / std::max(o.resolution, 0.1);
  const DrawnRegion region(e.mesh, kOutlineMargin * target);
  rep.spring_steps =
      inflate_within_outline(m, mask, avg, region, std::max(o.inflation, 0.0), o.deadline).steps;
  if (o.anisotropic_iterations > 0) anisotropic_smooth(m, mask, o.anisotropic_iterations);
  rep.stage_ms["smooth"] = ms();
  rep.self_intersections = static_cast<int>(self_intersecting_pairs(m, 100000).size());
  rep.stage_ms["check"] = ms();
  return m;
}

}  // namespace smoothsketch::surface
