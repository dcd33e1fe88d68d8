// The surface stage: lift (z only), remesh, smooth, verify.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "smoothsketch/error.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "smoothsketch/surface.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median_planar_edge(const TriMesh& m, const surface::EdgeTable& t) {
  std::vector<double> l;
  l.reserve(t.edges.size());
  for (const auto& e : t.edges)
    l.push_back(std::hypot(m.vertices[e[0]][0] - m.vertices[e[1]][0], m.vertices[e[0]][1] - m.vertices[e[1]][1]));
  if (l.empty()) return 0.05;
  std::nth_element(l.begin(), l.begin() + l.size() / 2, l.end());
  return std::max(l[l.size() / 2], 1e-4);
}

surface::MoveMask folds_z_only(const std::vector<bool>& on_fold) {
  surface::MoveMask m = surface::MoveMask::all(on_fold.size());
  for (size_t v = 0; v < on_fold.size(); ++v)
    if (on_fold[v]) m.free[v] = {false, false, true};
  return m;
}

// Largest order violation the smooth order solve may leave (normalized frame).
constexpr double kOrderTolerance = 1e-3;
constexpr int kSmoothOrderRounds = 8;
constexpr int kStackedOrderRounds = 3;  // a shape in front of another settles in a few
// Depth between consecutive clusters of the embedding (rest length 1) maps to this many
// times the tallest inflation height: stacked bodies clear each other with room to spare.
constexpr double kEmbeddingDepthScale = 1.0;

// Fraction of the way to its 1-ring centre a vertex over a contour moves (see below).
constexpr double kContourNudge = 0.3;

void nudge_off_contours(TriMesh& m, const Embedding& e, const std::vector<bool>& on_fold,
                        const surface::EdgeTable& edges, double amount) {
  const size_t nv = m.vertices.size();
  if (e.vertex_site.size() != nv || on_fold.size() != nv) return;
  std::vector<char> site_has_fold;
  for (size_t v = 0; v < nv; ++v) {
    const int s = e.vertex_site[v];
    if (s < 0) continue;
    if (site_has_fold.size() <= static_cast<size_t>(s)) site_has_fold.resize(s + 1, 0);
    if (on_fold[v]) site_has_fold[s] = 1;
  }
  std::vector<std::array<double, 3>> sum(nv, {0, 0, 0});
  for (const auto& ed : edges.edges)
    for (int k = 0; k < 2; ++k) {
      auto& a = sum[ed[k]];
      const Vec3& q = m.vertices[ed[1 - k]];
      a[0] += q[0], a[1] += q[1], a[2] += 1;
    }
  const TriMesh before = m;
  for (size_t v = 0; v < nv; ++v) {
    const int s = e.vertex_site[v];
    if (on_fold[v] || s < 0 || static_cast<size_t>(s) >= site_has_fold.size() || !site_has_fold[s] || sum[v][2] == 0)
      continue;
    const double cx = sum[v][0] / sum[v][2], cy = sum[v][1] / sum[v][2];
    m.vertices[v][0] = before.vertices[v][0] + amount * (cx - before.vertices[v][0]);
    m.vertices[v][1] = before.vertices[v][1] + amount * (cy - before.vertices[v][1]);
  }
}

size_t count_self_intersections(const TriMesh& m) { return self_intersecting_pairs(m, 1000).size(); }
}  // namespace

TriMesh smooth_surface(const Embedding& e, const SurfaceOptions& o) { return smooth_surface(e, o, nullptr); }

TriMesh smooth_surface(const Embedding& input, const SurfaceOptions& o, SurfaceReport* report) {
  SurfaceReport local;
  SurfaceReport& rep = report ? *report : local;
  rep = SurfaceReport{};
  if (input.mesh.faces.empty()) throw Error("surface: the embedding has no faces");
  auto t0 = Clock::now();
  // Sheets of one stack stay an edge length apart, so later steps cannot make them touch.
  const surface::EdgeTable in_edges = surface::edge_table(input.mesh);
  const double w = median_planar_edge(input.mesh, in_edges);
  surface::LiftOptions lo;
  lo.inflation = o.inflation;
  lo.gap = std::max(lo.gap, w);
  // The smooth order solve settles in a few rounds when it can; when it cannot (cusp and T
  // drawings) more rounds only cost time before the embedding-order fallback below.
  lo.max_rounds = kSmoothOrderRounds;
  // The depth order is solved once, on the embedding's own mesh; the refined mesh
  // interpolates that base (refinement carries z linearly) and re-solves only the cheap
  // inflation term, whose fold behaviour is what needs the resolution.
  // Stacked drawings (more than two sheets anywhere: cusps, T-junctions, a shape in front of
  // another) give the smooth order solve only a few rounds (each costs a factorization) before
  // taking their depth order from the embedding.
  int max_sheets = 0;
  for (const Panel& p : input.panels) max_sheets = std::max(max_sheets, p.sheet + 1);
  surface::LiftOptions first = lo;
  if (max_sheets > 2) first.max_rounds = kStackedOrderRounds;
  surface::LiftResult coarse = surface::lift_embedding(input, in_edges, surface::fold_patches(input, in_edges), first);
  // When the smooth order solve leaves a stack out of order (drawings with cusps and
  // T-junctions), take the order from the embedding itself and scale the inflation down only
  // where it would break it; refinement would re-solve the inflation term, so it is skipped.
  const bool embedding_order = coarse.max_order_violation > kOrderTolerance;
  if (embedding_order) {
    double umax = 0;
    for (double h : coarse.height) umax = std::max(umax, std::abs(h));
    coarse = surface::lift_by_embedding_order(input, in_edges, coarse, kEmbeddingDepthScale * std::max(umax, w),
                                              2 * lo.gap);
  }
  rep.used_embedding_order = embedding_order;
  rep.stage_ms["order"] = ms_since(t0);
  t0 = Clock::now();
  int refine_rounds = 0;
  Embedding based = input;
  for (size_t v = 0; v < based.mesh.vertices.size(); ++v) based.mesh.vertices[v][2] = coarse.base[v];
  const Embedding e = o.remesh
                          ? input
                          : surface::refine_by_bending(based, o.inflation, o.max_bend_deg, o.refine_rounds, &refine_rounds);
  rep.refine_rounds = refine_rounds;
  rep.stage_ms["refine"] = ms_since(t0);
  t0 = Clock::now();
  const surface::EdgeTable edges = surface::edge_table(e.mesh);
  const surface::Patches patches = surface::fold_patches(e, edges);
  surface::LiftResult lifted = coarse;
  if (refine_rounds > 0) {
    surface::LiftOptions li = lo;
    li.inflation_only = true;
    lifted = surface::lift_embedding(e, edges, patches, li);
    lifted.base.resize(e.mesh.vertices.size());
    for (size_t v = 0; v < e.mesh.vertices.size(); ++v) {
      lifted.base[v] = e.mesh.vertices[v][2];
      lifted.mesh.vertices[v][2] = lifted.base[v] + lifted.height[v];
    }
    lifted.rounds = coarse.rounds, lifted.max_order_violation = coarse.max_order_violation;
    // The refined mesh carries the embedding-order base in z: scale its new inflation term
    // against that order again.
    if (embedding_order) lifted = surface::lift_by_embedding_order(e, edges, lifted, 1.0, 2 * lo.gap);
  }
  rep.patches = patches.count;
  rep.order_rounds = lifted.rounds;
  rep.max_order_violation = lifted.max_order_violation;
  rep.stage_ms["lift"] = ms_since(t0);

  TriMesh current = lifted.mesh;
  std::vector<bool> on_fold = patches.vertex_on_fold;
  if (o.remesh) {
    // The paper's remeshing (CGAL isotropic remeshing), projecting onto a fold-refined copy
    // of the lift. Target edge: the embedding's spacing, finer on thin patches (a tube of
    // radius r has dihedral angles about L / r), at most 3 times finer.
    t0 = Clock::now();
    std::vector<double> umax(patches.count, 0.0);
    for (size_t f = 0; f < e.mesh.faces.size(); ++f)
      for (int v : e.mesh.faces[f])
        umax[patches.face_patch[f]] = std::max(umax[patches.face_patch[f]], std::abs(lifted.height[v]));
    double rmin = 1e300;
    for (double u : umax)
      if (u > 0) rmin = std::min(rmin, u / (std::sqrt(2.0) * std::max(o.inflation, 0.25)));
    const double target = std::clamp(0.25 * rmin, w / 3, w);
    const surface::Reference ref = surface::fold_refined_reference(lifted.mesh, lifted, patches, o.inflation, 4);
    surface::RemeshResult rm =
        surface::isotropic_remesh(lifted.mesh, patches.face_patch, patches.edge_is_fold, edges, target, 3, &ref);
    current = std::move(rm.mesh);
    on_fold = std::move(rm.vertex_on_fold);
    rep.stage_ms["remesh"] = ms_since(t0);
  }
  TriMesh best = current;
  const int iters = static_cast<int>(std::lround(10 * o.smoothing));
  if (iters > 0 || o.anisotropic_iterations > 0) {
    t0 = Clock::now();
    surface::MoveMask mask = folds_z_only(on_fold);
    if (o.remesh) {
      // After remeshing: the paper's smoothing, folds in z only.
      surface::taubin_smooth(current, mask, iters);
    } else {
      // On the lift the inflation term is already smooth (and graded meshes do not suit the
      // umbrella operator); smooth the depth-order base, the part with kinks, in z only.
      for (auto& f : mask.free) f = {false, false, true};
      TriMesh base = current;
      for (size_t v = 0; v < base.vertices.size(); ++v) base.vertices[v][2] = lifted.base[v];
      surface::taubin_smooth(base, mask, iters);
      for (size_t v = 0; v < base.vertices.size(); ++v) current.vertices[v][2] = base.vertices[v][2] + lifted.height[v];
    }
    if (o.anisotropic_iterations > 0) surface::anisotropic_smooth(current, mask, o.anisotropic_iterations);
    rep.stage_ms["smooth"] = ms_since(t0);
  }
  if (!o.remesh) {
    // A sheet passing over (or under) a contour has vertices exactly over that contour, so a
    // hidden fold would lie on the very edges of the sheet hiding it: nudge those vertices a
    // little toward their 1-ring centre, so every hidden fold runs strictly inside the
    // triangles in front of it. Folds and the outline do not move.
    nudge_off_contours(current, e, on_fold, edges, kContourNudge);
    nudge_off_contours(best, e, on_fold, edges, kContourNudge);
  }
  // Keep the last state without self-intersections: smoothed, else unsmoothed.
  t0 = Clock::now();
  const size_t bad = count_self_intersections(current);
  if (bad == 0) {
    best = std::move(current);
  } else {
    rep.fell_back = true;
    rep.self_intersections = static_cast<int>(count_self_intersections(best));
  }
  rep.stage_ms["check"] = ms_since(t0);
  return best;
}

}  // namespace smoothsketch
