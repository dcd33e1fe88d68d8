// SPDX-License-Identifier: GPL-3.0-or-later
// The surface stage: lift (z only), remesh, smooth, verify.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "adaptive_remesh.hpp"
#include "paper_surface.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "smoothsketch/surface.hpp"
#include "smoothsketch/tolerances.hpp"
#include "surface_steps.hpp"

namespace smoothsketch {

namespace {
// The least median planar edge (normalized frame): a drawing of coincident points still gets
// a non-zero length scale.
constexpr double kMinMedianEdge = 1e-4;
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median_planar_edge(const TriMesh& m, const surface::EdgeTable& t) {
  std::vector<double> l;
  l.reserve(t.edges.size());
  for (const auto& e : t.edges)
    l.push_back(std::hypot(m.vertices[e[0]][0] - m.vertices[e[1]][0],
                           m.vertices[e[0]][1] - m.vertices[e[1]][1]));
  if (l.empty()) return 0.05;
  std::nth_element(l.begin(), l.begin() + l.size() / 2, l.end());
  return std::max(l[l.size() / 2], kMinMedianEdge);
}

// Largest order violation the smooth order solve may leave (normalized frame).
constexpr double kOrderTolerance = 1e-3;
constexpr int kSmoothOrderRounds = 8;
// Depth between consecutive clusters of the embedding (rest length 1) maps to this many
// times the tallest inflation height: stacked bodies clear each other with room to spare.
constexpr double kEmbeddingDepthScale = 1.0;

// Fraction of the way to its 1-ring centre a vertex over a contour moves (see below).
constexpr double kContourNudge = 0.3;
// Unrelated sheets of a stack (a body behind another) keep this fraction of the thickest
// inflation height between them.
constexpr double kStackGapPerThickness = 0.2;
// The base under the inflation: the smoothest (thin-plate) base that keeps the embedding's
// order, pulled toward the embedding's depths over this length (normalized frame), in at most
// this many active-set rounds (each holds one more pair). Off: umbrella steps with push-apart
// instead, which leave a crease where a front sheet clears a body behind it (docs/surface.md).
constexpr bool kThinPlateBase = true;
constexpr double kBasePullLength = 0.5;
constexpr int kBaseActiveSetRounds = 30;
constexpr int kBaseSmoothingIterations = 100;  // umbrella steps, when !kThinPlateBase
// Remeshing: target edge = kTargetPerRadius x the patch radius within [kMinTarget, kMaxTarget]
// (normalized frame, drawing fitted in [-1, 1]^2), divided by the density (mesh_density).
// 0.18 rad of turn per edge before the subdivision, so tubes, legs and genus-2 holes stay
// within the angle bar; the cap below keeps big round bodies coarse (docs/surface.md).
constexpr double kTargetPerRadius = 0.18;
constexpr double kMinTarget = 0.015;
constexpr double kAdaptiveDensity = 0.7;  // see mesh_density in surface.hpp
// With Loop subdivision after smoothing, the stages before it work this much coarser. Less
// is not safe: a thin tube gets one or two embedding triangles across and its lift ripples,
// and a small sphere is remeshed too coarse (docs/surface.md).
constexpr double kSubdividedDensity = 0.57;
// Rings over which a fold's shift back onto the drawing fades into its sheets (after smoothing
// and in the subdivision): 4 measured best on the corpus (2 and 8 fail 4 and 1 more drawings).
constexpr int kFoldFadeRings = 4;
// The caps are set by what saddles (genus 2, a peanut's waist) and cusp lips need: their
// curvature shows in neither the patch radius nor the fold parabola (the adaptive remesher's
// curvature targets see only some of it).
constexpr double kMaxTarget = 0.05;
constexpr double kStackedMaxTarget = 0.04;  // cusps, T-junctions, bodies in front of others
constexpr double kFoldRadiusQuantile = 0.05;
constexpr int kRemeshIterations =
    1;  // 2 doubles the remeshing time; no gain measured on the corpus
// The adaptive remesher's split / collapse / flip / relax rounds before the subdivision: two
// keep the corpus within the angle bar, a third only costs time (docs/surface.md).
constexpr int kAdaptiveRemeshRounds = 2;
// Around cusps and T-junctions: kCornerZoneScale x the target within kCornerZoneRadius. With
// the subdivision after smoothing 0.7 keeps every drawing within the angle bar with fewer faces
// than 0.5; 1 (no zone) does not (docs/surface.md).
constexpr double kCornerZoneScale = 0.7;
constexpr double kCornerZoneRadius = 0.25;
// Levels of 1-to-4 splits next to folds in the surface the remesher projects onto, at the
// default resolution (one fewer per halving of the resolution: coarser output needs less).
constexpr int kReferenceFoldLevels = 4;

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
      a[0] += q[0];
      a[1] += q[1];
      a[2] += 1;
    }
  const TriMesh before = m;
  for (size_t v = 0; v < nv; ++v) {
    const int s = e.vertex_site[v];
    if (on_fold[v] || s < 0 || static_cast<size_t>(s) >= site_has_fold.size() ||
        !site_has_fold[s] || sum[v][2] == 0)
      continue;
    const double cx = sum[v][0] / sum[v][2], cy = sum[v][1] / sum[v][2];
    m.vertices[v][0] = before.vertices[v][0] + amount * (cx - before.vertices[v][0]);
    m.vertices[v][1] = before.vertices[v][1] + amount * (cy - before.vertices[v][1]);
  }
}

size_t count_self_intersections(const TriMesh& m) {
  return self_intersecting_pairs(m, 1000).size();
}
bool self_intersects(const TriMesh& m) { return !self_intersecting_pairs(m, 1).empty(); }

// Remeshing and smoothing must not change what the embedding is: closed, manifold, oriented,
// the same Euler characteristic and components.
bool same_surface(const TriMesh& m, const Embedding& e) {
  const MeshTopology t = mesh_topology(m);
  return t.closed() && t.edge_manifold() && t.oriented() &&
         t.euler_characteristic == e.euler_characteristic && t.components == e.components;
}

// Each patch its own target (patch borders are folds, constrained anyway, so this adds no
// zone border): a strip of half-width r lifts to sqrt(2) r k, and a flatter inflation
// sharpens the rim (an ellipse's is b^2 / a).
std::vector<double> patch_radius(const surface::LiftResult& lift, const surface::Patches& patches,
                                 const TriMesh& mesh, double k) {
  std::vector<double> umax(patches.count, 0.0);
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int v : mesh.faces[f])
      umax[patches.face_patch[f]] = std::max(umax[patches.face_patch[f]], std::abs(lift.height[v]));
  std::vector<double> radius(patches.count, 1e300);
  for (int p = 0; p < patches.count; ++p)
    if (umax[p] > 0) radius[p] = umax[p] / std::sqrt(2.0) * std::min(1.0, k);
  return radius;
}

// Folds: z = 2 k sqrt(g d) across a fold where h grows as g d is a parabola of tip radius
// 2 k^2 g, tight where a two-sheet patch is narrow. A low percentile over each patch's faces
// along folds, so a few sliver faces do not decide. (In stacked drawings h is nearly flat
// along hidden folds near cusps while the base ramps steeply there: the parabola says
// nothing, and the stacked cap does the work.)
void tighten_at_folds(const surface::LiftResult& lift, const surface::Patches& patches,
                      const TriMesh& mesh, double k, std::vector<double>& radius) {
  std::vector<std::vector<double>> fold_radius(patches.count);
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const Tri& tri = mesh.faces[f];
    if (!(patches.vertex_on_fold[tri[0]] || patches.vertex_on_fold[tri[1]] ||
          patches.vertex_on_fold[tri[2]]))
      continue;
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
    const double det = ux * vy - uy * vx;
    if (std::abs(det) < kNonZero) continue;
    const double dh1 = lift.h[tri[1]] - lift.h[tri[0]], dh2 = lift.h[tri[2]] - lift.h[tri[0]];
    const double gx = (dh1 * vy - dh2 * uy) / det, gy = (dh2 * ux - dh1 * vx) / det;
    fold_radius[patches.face_patch[f]].push_back(2 * k * k * std::hypot(gx, gy));
  }
  for (int p = 0; p < patches.count; ++p) {
    auto& r = fold_radius[p];
    if (r.empty()) continue;
    const size_t q = static_cast<size_t>(kFoldRadiusQuantile * static_cast<double>(r.size() - 1));
    std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(q), r.end());
    radius[p] = std::min(radius[p], r[q]);
  }
}

// Faces near the vertices over planar vertices of the drawing (cusps and T-junctions).
std::vector<char> corner_zones(const Embedding& e) {
  const TriMesh& mesh = e.mesh;
  std::vector<Vec2> corners;
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    if (v < e.vertex_cluster.size() && e.vertex_cluster[v] >= 0)
      corners.push_back({mesh.vertices[v][0], mesh.vertices[v][1]});
  auto in_corner_zone = [&](const Vec3& a) {
    for (const Vec2& c : corners)
      if (std::hypot(a[0] - c.x, a[1] - c.y) < kCornerZoneRadius) return true;
    return false;
  };
  std::vector<char> corner_zone(mesh.faces.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    corner_zone[f] = in_corner_zone(mesh.vertices[mesh.faces[f][0]]);
  return corner_zone;
}

// Finer targets where the lift bends tighter than its patch radius says, outside the corner
// zones, where h flattens for another reason.
void cap_by_local_radius(const surface::LiftResult& lift, const TriMesh& mesh, bool stacked,
                         double k, double res, double min_target,
                         const std::vector<double>& vertex_radius,
                         const std::vector<bool>& visible_fold,
                         const std::vector<char>& corner_zone, std::vector<double>& target) {
  // Visible folds, stacked or not: the parabola's tip radius 2 k^2 |grad h| face by face, so
  // a narrowing leg's tip (where h flattens) is meshed as finely as its rim turns.
  for (size_t f = 0; f < mesh.faces.size() && stacked; ++f) {
    const Tri& tri = mesh.faces[f];
    if (corner_zone[f] || !(visible_fold[tri[0]] || visible_fold[tri[1]] || visible_fold[tri[2]]))
      continue;
    const double g = surface::planar_gradient_norm(mesh, tri, lift.h);
    if (g > 0)
      target[f] = std::min(target[f], std::max(kTargetPerRadius * 2 * k * k * g / res, min_target));
  }
  // The patch radius is its widest part's: a narrower part (the band between a hole and the
  // outline) takes its own half-width, the strip radius (a disc's centre keeps the patch
  // radius).
  const std::vector<double> strip = surface::strip_radius(mesh, lift.h);
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    if (!corner_zone[f] && strip[f] > 0)
      target[f] = std::min(
          target[f], std::max(kTargetPerRadius * strip[f] * std::min(1.0, k) / res, min_target));
  // The same fraction of the local radius (a per-vertex field only the adaptive remesher can
  // follow without zone borders).
  if (!vertex_radius.empty())
    for (size_t f = 0; f < mesh.faces.size(); ++f)
      for (int v : mesh.faces[f])
        target[f] =
            std::min(target[f], std::max(kTargetPerRadius * vertex_radius[v] / res, min_target));
}

// A face budget keeps big, busy drawings inside the time limit: the lift's area over the
// area of an equilateral triangle of the target edge estimates the remeshed face count;
// past the budget every target grows by the same factor.
void fit_face_budget(const surface::LiftResult& lift, const TriMesh& mesh, double face_budget,
                     double res, std::vector<double>& target) {
  double estimate = 0;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const Vec3 &a = lift.mesh.vertices[mesh.faces[f][0]], &b = lift.mesh.vertices[mesh.faces[f][1]],
               &c = lift.mesh.vertices[mesh.faces[f][2]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2], vx = c[0] - a[0],
                 vy = c[1] - a[1], vz = c[2] - a[2];
    const double area =
        0.5 * std::sqrt(std::pow(uy * vz - uz * vy, 2) + std::pow(uz * vx - ux * vz, 2) +
                        std::pow(ux * vy - uy * vx, 2));
    estimate += area / (std::sqrt(3.0) / 4 * target[f] * target[f]);
  }
  const double budget = std::max(face_budget, 100.0) * res * res;
  if (estimate > budget)
    for (double& x : target) x *= std::sqrt(estimate / budget);
}

// Target edge length per face of the lift for the remesher: a fraction of the radius of
// curvature (a tube of radius r meshed at L bends about L / r per edge) within bounds in the
// normalized frame, divided by the resolution option.
std::vector<double> face_targets(const surface::LiftResult& lift, const surface::Patches& patches,
                                 const Embedding& e, bool stacked, const SurfaceOptions& o,
                                 const std::vector<double>& vertex_radius,
                                 const std::vector<bool>& visible_fold) {
  const TriMesh& mesh = e.mesh;
  const double k = std::max(o.inflation, 0.25);
  const double res = mesh_density(o);
  std::vector<double> radius = patch_radius(lift, patches, mesh, k);
  if (!stacked) tighten_at_folds(lift, patches, mesh, k, radius);
  // A coarser resolution coarsens what can take it, not what is already at the smallest
  // target (a thin tube at its smallest target crosses it in a few edges already).
  const double min_target = kMinTarget / std::max(res, 1.0);
  std::vector<double> patch_target(patches.count);
  for (int p = 0; p < patches.count; ++p)
    patch_target[p] = std::max(
        std::min(kTargetPerRadius * radius[p], stacked ? kStackedMaxTarget : kMaxTarget) / res,
        min_target);
  std::vector<double> target(mesh.faces.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f) target[f] = patch_target[patches.face_patch[f]];
  const std::vector<char> corner_zone = corner_zones(e);
  cap_by_local_radius(lift, mesh, stacked, k, res, min_target, vertex_radius, visible_fold,
                      corner_zone, target);
  // Around cusps and T-junctions the folds turn sharply: a finer zone there, graded into the
  // rest.
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    if (corner_zone[f]) target[f] *= kCornerZoneScale;
  fit_face_budget(lift, mesh, o.face_budget, res, target);
  return target;
}

// Puts the visible fold vertices of `m` back where the remesher left them (on the drawing) and
// moves the vertices within kFoldFadeRings rings of them along, the shift fading: the rim
// smoothing rounded, moved back out as a whole rather than pinned at its crest.
void fade_visible_folds_back(TriMesh& m, const surface::RemeshResult& rm,
                             const std::vector<bool>& hidden) {
  const size_t n = m.vertices.size();
  std::vector<bool> visible(n, false);
  std::vector<Vec3> shift(n, Vec3{0, 0, 0});
  for (size_t v = 0; v < n; ++v) {
    if (!rm.vertex_on_fold[v] || hidden[v]) continue;
    visible[v] = true;
    shift[v] = {rm.mesh.vertices[v][0] - m.vertices[v][0],
                rm.mesh.vertices[v][1] - m.vertices[v][1], 0};
    m.vertices[v][0] = rm.mesh.vertices[v][0];
    m.vertices[v][1] = rm.mesh.vertices[v][1];
  }
  surface::fade_shift(m, visible, std::move(shift), kFoldFadeRings);
}

}  // namespace

double mesh_density(const SurfaceOptions& o) {
  // Each level past the first halves the density again (it doubles it back).
  const double subdivided =
      o.subdivisions > 0 ? kSubdividedDensity * std::ldexp(1.0, 1 - o.subdivisions) : 1.0;
  return std::max(o.resolution, 0.1) * (o.remesher == Remesher::Adaptive ? kAdaptiveDensity : 1.0) *
         subdivided;
}

double lift_density(const SurfaceOptions& o) {
  SurfaceOptions at_least_default = o;
  at_least_default.resolution = std::max(o.resolution, 1.0);
  return mesh_density(at_least_default);
}

TriMesh smooth_surface(const Embedding& e, const SurfaceOptions& o) {
  return smooth_surface(e, o, nullptr);
}

namespace {
// The lift with every stack's sheets in depth order, and whether the drawing is stacked.
struct OrderedLift {
  surface::LiftResult lifted;
  bool stacked = false;
};

OrderedLift depth_ordered_lift(const Embedding& input, const SurfaceOptions& o,
                               const surface::EdgeTable& in_edges,
                               const surface::Patches& in_patches, SurfaceReport& rep) {
  const Deadline& deadline = o.deadline;
  // Sheets of one stack stay an edge length apart, so later steps cannot make them touch.
  const double w = median_planar_edge(input.mesh, in_edges);
  surface::LiftOptions lo;
  lo.inflation = o.inflation;
  lo.gap = std::max(lo.gap, w);
  lo.max_rounds = kSmoothOrderRounds;
  int max_sheets = 0;
  for (const Panel& p : input.panels) max_sheets = std::max(max_sheets, p.sheet + 1);
  // Stacked drawings (more than two sheets somewhere: cusps, T-junctions, a shape in front of
  // another) take their depth order from the embedding: the smooth order solve costs a
  // factorization per round and rarely satisfies them. Two-sheet drawings solve it directly.
  const bool stacked = max_sheets > 2;
  surface::LiftResult lifted;
  if (!stacked) lifted = surface::lift_embedding(input, in_edges, in_patches, lo);
  const bool embedding_order = stacked || lifted.max_order_violation > kOrderTolerance;
  deadline.check("the surface stage's depth order");
  if (embedding_order) {
    surface::LiftOptions li = lo;
    li.inflation_only = true;
    lifted = surface::lift_embedding(input, in_edges, in_patches, li);
    double umax = 0;
    for (double h : lifted.height) umax = std::max(umax, std::abs(h));
    // Unrelated sheets of a stack keep a fifth of the thickest body between them: clearly
    // behind, and room for the smoothing steps below; at least the remesher's target edge in
    // stacked zones next to cusps (before any face budget: a length fixed by the resolution,
    // not one the embedding's triangles decide; the default's when coarser, see lift_density),
    // and never less than twice the default gap.
    const double stacked_edge = kStackedMaxTarget * kCornerZoneScale / lift_density(o);
    const double gap =
        std::max({2 * surface::LiftOptions{}.gap, stacked_edge, kStackGapPerThickness * umax});
    surface::EmbeddingOrderOptions eo;
    eo.thin_plate = kThinPlateBase;
    eo.smoothing_iterations = kBaseSmoothingIterations;
    eo.pull_length = kBasePullLength;
    eo.thin_plate_rounds = kBaseActiveSetRounds;
    lifted = surface::lift_by_embedding_order(input, in_edges, lifted,
                                              kEmbeddingDepthScale * std::max(umax, w), gap, eo);
  }
  rep.used_embedding_order = embedding_order;
  rep.order_rounds = lifted.rounds;
  rep.max_order_violation = lifted.max_order_violation;
  return {std::move(lifted), stacked};
}

// The last resort: the lift, nudged off the contours it passes over.
TriMesh lift_fallback(const surface::LiftResult& lifted, const Embedding& input,
                      const surface::Patches& in_patches, const surface::EdgeTable& in_edges) {
  TriMesh m = lifted.mesh;
  nudge_off_contours(m, input, in_patches.vertex_on_fold, in_edges, kContourNudge);
  return m;
}

// The lift's fold vertices that no sheet hides.
std::vector<bool> visible_fold_vertices(const Embedding& input, const surface::EdgeTable& in_edges,
                                        const surface::Patches& in_patches,
                                        const surface::LiftResult& lifted) {
  std::vector<bool> visible_fold = in_patches.vertex_on_fold;
  const std::vector<bool> hidden = surface::hidden_fold_vertices(
      input, in_edges, in_patches, lifted.mesh, lifted.mesh, in_patches.vertex_on_fold);
  for (size_t v = 0; v < visible_fold.size(); ++v) visible_fold[v] = visible_fold[v] && !hidden[v];
  return visible_fold;
}

// Remeshes the lift to the per-face targets, adaptively or isotropically; `t0` is when the
// reference's timing began.
surface::RemeshResult remesh_lift(const Embedding& input, const SurfaceOptions& o,
                                  const surface::EdgeTable& in_edges,
                                  const surface::Patches& in_patches,
                                  const surface::LiftResult& lifted, bool stacked,
                                  const std::vector<bool>& visible_fold, SurfaceReport& rep,
                                  Clock::time_point t0) {
  const Deadline& deadline = o.deadline;
  surface::RemeshResult rm;
  const std::vector<double> targets =
      face_targets(lifted, in_patches, input, stacked, o,
                   o.remesher == Remesher::Adaptive
                       ? surface::curvature_radius(lifted.mesh, in_edges, in_patches)
                       : std::vector<double>{},
                   visible_fold);
  if (o.remesher == Remesher::Adaptive) {
    // The per-face targets become a field over the embedding's vertices (the finest of
    // their faces); the remesher grades it.
    std::vector<double> field(lifted.mesh.vertices.size(), 1e300);
    for (size_t f = 0; f < lifted.mesh.faces.size(); ++f)
      for (int v : lifted.mesh.faces[f]) field[v] = std::min(field[v], targets[f]);
    const surface::LiftSurface lift_surface(lifted.mesh, lifted, in_patches, in_edges, o.inflation);
    surface::AdaptiveRemeshOptions ao;
    ao.deadline = deadline;
    ao.min_target = kMinTarget / mesh_density(o) / 4;
    ao.iterations = kAdaptiveRemeshRounds;
    ao.pinned.assign(lifted.mesh.vertices.size(), false);
    for (size_t v = 0; v < ao.pinned.size() && v < input.vertex_cluster.size(); ++v)
      ao.pinned[v] = input.vertex_cluster[v] >= 0;
    surface::AdaptiveRemeshStats st;
    rep.stage_ms["reference"] = ms_since(t0);
    t0 = Clock::now();
    rm = surface::adaptive_remesh(lifted.mesh, lift_surface, in_patches, in_edges, std::move(field),
                                  ao, &st);
    rep.remesh_splits = st.splits;
    rep.remesh_collapses = st.collapses;
    rep.remesh_flips = st.flips;
  } else {
    const int levels =
        std::clamp(static_cast<int>(std::lround(kReferenceFoldLevels + std::log2(mesh_density(o)))),
                   1, kReferenceFoldLevels + 2);
    const surface::Reference ref =
        surface::fold_refined_reference(lifted.mesh, lifted, in_patches, o.inflation, levels);
    deadline.check("the surface stage's remeshing");
    rep.stage_ms["reference"] = ms_since(t0);
    t0 = Clock::now();
    rm = surface::isotropic_remesh(lifted.mesh, in_patches.face_patch, in_patches.edge_is_fold,
                                   in_edges, targets, kRemeshIterations, &ref);
  }
  rep.stage_ms["remesh"] = ms_since(t0);
  deadline.check("the surface stage's remeshing");
  return rm;
}

// Taubin smoothing, spring inflation and anisotropic smoothing of the remeshed surface, its
// visible folds put back on the drawing after.
TriMesh smooth_remeshed(const Embedding& input, const SurfaceOptions& o,
                        const surface::EdgeTable& in_edges, const surface::Patches& in_patches,
                        const surface::LiftResult& lifted, const surface::RemeshResult& rm,
                        SurfaceReport& rep) {
  const Deadline& deadline = o.deadline;
  const auto t0 = Clock::now();
  TriMesh current = rm.mesh;
  const int iters = static_cast<int>(std::lround(10 * o.smoothing));
  // Every vertex moves freely while smoothing, visible folds too: held in x, y, a fold stays
  // put while the rim beside it shrinks toward its centre of curvature (Taubin's lambda
  // steps, the springs), and a leg tip or tube cap becomes a knife edge along the drawn
  // contour. After smoothing the visible folds go back onto the drawing, their sheets
  // moved along (fade_visible_folds_back); hidden folds are no constraint and stay.
  const std::vector<bool> hidden = surface::hidden_fold_vertices(
      input, in_edges, in_patches, lifted.mesh, rm.mesh, rm.vertex_on_fold);
  const surface::MoveMask mask{
      std::vector<std::array<bool, 3>>(current.vertices.size(), {true, true, true}),
      rm.vertex_on_fold};
  // One neighbour average for both steps (the fold vertices' sheets, above or below them in
  // z, as remeshed: smoothing does not swap them).
  const surface::NeighbourAverage avg =
      surface::neighbour_average(current, surface::edge_table(current), mask);
  if (iters > 0) surface::taubin_smooth(current, mask, avg, iters);
  if (o.spring_steps > 0) {
    surface::InflateOptions io;
    io.pressure = surface::equilibrium_pressure(current, mask, avg, true);
    io.max_steps = o.spring_steps;
    io.keep_outline = true;
    io.gas_law = true;
    io.deadline = deadline;
    rep.spring_steps = surface::mass_spring_inflate(current, mask, avg, io);
  }
  if (o.anisotropic_iterations > 0)
    surface::anisotropic_smooth(current, mask, o.anisotropic_iterations);
  fade_visible_folds_back(current, rm, hidden);
  rep.stage_ms["smooth"] = ms_since(t0);
  return current;
}

// Loop subdivision: four times the faces at a fraction of remeshing that fine, the
// angles between faces about halved. The remeshed mesh, split linearly alike, stays the
// embedded state to fall back to.
void subdivide(TriMesh& current, surface::RemeshResult& rm, const SurfaceOptions& o) {
  const Deadline& deadline = o.deadline;
  std::vector<int> patch = rm.face_patch;
  for (int level = 0; level < o.subdivisions; ++level) {
    surface::Subdivision sd = surface::loop_subdivide(current, patch, kFoldFadeRings, &rm.mesh);
    current = std::move(sd.mesh);
    rm.mesh = std::move(sd.linear);
    rm.vertex_on_fold = std::move(sd.vertex_on_fold);
    patch = std::move(sd.face_patch);
    deadline.check("the surface stage's subdivision");  // each level has 4x the faces
  }
  rm.face_patch = std::move(patch);
}

// Keep the last state without self-intersections: smoothed (mended locally where it
// intersects), remeshed, else the lift itself (embedded by construction).
TriMesh embedded_result(TriMesh& current, surface::RemeshResult& rm, bool remesh_kept_surface,
                        const Embedding& input, const surface::EdgeTable& in_edges,
                        const surface::Patches& in_patches, const surface::LiftResult& lifted,
                        const Deadline& deadline, SurfaceReport& rep) {
  TriMesh result;
  if (!remesh_kept_surface) {
    rep.remesh_failed = true;
    rep.fell_back = true;
    result = lift_fallback(lifted, input, in_patches, in_edges);
  } else if (int reverted = 0;
             surface::revert_where_intersecting(current, rm.mesh, reverted, deadline)) {
    // Smoothing moved some sheets into each other (thin lips next to cusps): there, and a few
    // rings around, the remeshed positions (embedded) come back.
    rep.reverted_vertices = reverted;
    result = std::move(current);
  } else if (deadline.check("the surface stage's self-intersection test");
             !self_intersects(rm.mesh)) {
    rep.fell_back = true;
    result = std::move(rm.mesh);
  } else {
    rep.fell_back = true;
    result = lift_fallback(lifted, input, in_patches, in_edges);
    rep.self_intersections = static_cast<int>(count_self_intersections(result));
  }
  return result;
}
}  // namespace

TriMesh smooth_surface(const Embedding& input, const SurfaceOptions& o, SurfaceReport* report) {
  SurfaceReport local;
  SurfaceReport& rep = report ? *report : local;
  rep = SurfaceReport{};
  if (input.mesh.faces.empty()) throw Error("surface: the embedding has no faces");
  if (o.method == SurfaceMethod::Paper) return surface::paper_surface(input, o, rep);
  const Deadline& deadline = o.deadline;
  auto t0 = Clock::now();
  const surface::EdgeTable in_edges = surface::edge_table(input.mesh);
  const surface::Patches in_patches = surface::fold_patches(input, in_edges);
  const OrderedLift ordered = depth_ordered_lift(input, o, in_edges, in_patches, rep);
  const surface::LiftResult& lifted = ordered.lifted;
  rep.patches = in_patches.count;
  rep.stage_ms["order"] = ms_since(t0);
  deadline.check("the surface stage's depth order");

  // The paper's chain: isotropic remeshing (CGAL, folds constrained, every vertex projected
  // onto the smooth lift of its own patch), then Taubin smoothing with folds moving in z only.
  t0 = Clock::now();
  surface::RemeshResult rm;
  TriMesh current;
  const std::vector<bool> visible_fold = visible_fold_vertices(input, in_edges, in_patches, lifted);
  try {
    rm =
        remesh_lift(input, o, in_edges, in_patches, lifted, ordered.stacked, visible_fold, rep, t0);
    current = smooth_remeshed(input, o, in_edges, in_patches, lifted, rm, rep);
  } catch (const LimitError&) {
    throw;
  } catch (const std::exception&) {
    // A remeshing precondition the lift did not meet (a degenerate patch, say): the lift is
    // a valid, embedded answer, so give that rather than fail the drawing.
    rep.remesh_failed = true;
    rep.fell_back = true;
    return lift_fallback(lifted, input, in_patches, in_edges);
  }
  deadline.check("the surface stage's smoothing");
  t0 = Clock::now();
  // One topology test, before subdividing: splitting 1-to-4 keeps the topology.
  const bool remesh_kept_surface = same_surface(rm.mesh, input);
  if (o.subdivisions > 0 && remesh_kept_surface) subdivide(current, rm, o);
  rep.stage_ms["subdivide"] = ms_since(t0);
  t0 = Clock::now();
  TriMesh result = embedded_result(current, rm, remesh_kept_surface, input, in_edges, in_patches,
                                   lifted, deadline, rep);
  rep.stage_ms["check"] = ms_since(t0);
  return result;
}

}  // namespace smoothsketch
