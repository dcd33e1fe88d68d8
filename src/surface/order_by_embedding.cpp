// SPDX-License-Identifier: GPL-3.0-or-later
// Depth order taken from the topological embedding itself, for drawings where the smooth
// order solve cannot satisfy every stack (cusps, T-junctions, pleats).
//
// The embedding (paper 5.1) is a topological embedding: at every site its vertices are in the
// right front-to-back order. So base = scale * z_embedding is a valid depth order, and the
// inflation term u = k sigma sqrt(h) is added scaled by a per-vertex factor alpha in [0, 1],
// lowered only where it would break that order. alpha = 0 everywhere is always valid, so the
// loop cannot fail; in practice alpha stays 1 on most of the surface and bodies stay round.
// Before that, the base is relaxed toward the smoothest one that keeps the order (umbrella
// steps with push-apart, or a thin-plate solve under the order, thin_plate_base.hpp); kept,
// with alpha = 1 everywhere, when every pair ends in order.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "lift_cusp_lips.hpp"
#include "surface_steps.hpp"
#include "thin_plate_base.hpp"

namespace smoothsketch::surface {

namespace {
// An order pair short of its gap by at most this (normalized frame) counts as in order: the
// sweeps stop at rounding instead of chasing it.
constexpr double kOrderDeficit = 1e-12;
// A cusp lip's depth bounds may move the base this many times the deepest lip's depth: the
// corpus's lips move it 2-8x; past that they have tilted a whole body about the held pairs
// (legs_overlap_c: 54x, a leg thrown 4.6 back, twice the drawing's width).
constexpr double kLipLever = 10.0;

// Consecutive vertices of each site's stack, front (larger embedding z) first.
struct Order {
  int front, back;
  double gap;
  bool two_folds;  // both on folds: two folds at one site
};

// The least gap, as a fraction of the full one: two sheets of one fold next to that fold.
constexpr double kLeastGapFraction = 0.1;
// The stacks' bounds hold pairs a fixed gap apart even where the inflation alone decides
// their order (a sheet vertex a hair from its fold, the sign of two vanishing inflation terms
// beside a T-junction): stiff pairs the thin plate answers by tilting whole bodies about them.
// Where the base they give spans more than this many times the base of bounds continuous
// there, the tilt is theirs and the continuous base is kept: 1.0-2.1x on the corpora, 6-8x
// where a mouse's or a wobbling pen's legs_overlap_c threw a leg back.
constexpr double kBaseSpanLever = 4.0;

// The gap a pair keeps: the full `gap` between unrelated sheets, less between the two sheets
// of one fold near that fold, where their inflation terms (and so their natural distance)
// go to zero together.
double pair_gap(double u_front, double u_back, double gap) {
  const double natural = u_front - u_back;
  if (natural <= 0) return gap;  // the inflation alone would cross them: keep them well apart
  return std::max(kLeastGapFraction * gap, std::min(gap, 0.25 * natural));
}

// The same, continuous in the natural distance where that is rounding: beside a T-junction
// or cusp both inflation terms vanish and the sign of their difference is decided by the
// drawing's last pixel (a mouse's integer pixels flip it). Two fold vertices at one site are
// two folds (a T-junction): the full gap; other pairs get it once the inflation crosses
// them by that gap.
double continuous_pair_gap(double u_front, double u_back, double gap, bool two_folds) {
  const double natural = u_front - u_back;
  const double least = kLeastGapFraction * gap;
  if (two_folds || natural > 0) return pair_gap(u_front, u_back, gap);
  return least + (gap - least) * std::min(1.0, -natural / gap);
}

// What the smooth base must give a pair beyond the inflation terms; with `relaxed`, where the
// inflation alone keeps two sheets of one fold in order, only that order: their least gap is
// a fixed step at a vanishing distance from the fold they share (a vertex a hair from it),
// which the thin plate gives by tilting whole bodies. The push-apart gives it locally.
double base_bound(const Order& c, const std::vector<double>& u, bool relaxed) {
  const double natural = u[c.front] - u[c.back];
  return relaxed && !c.two_folds && natural > 0 ? 0.0 : c.gap - natural;
}

double span(const std::vector<double>& x) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return x.empty() ? 0.0 : *hi - *lo;
}

// Gauss-Seidel sweeps over the pairs, each moving an out-of-order pair apart symmetrically;
// true when a sweep finds every pair in order (difference constraints: this converges when
// they are feasible, and the embedding's depths show they are).
bool push_apart(std::vector<double>& base, const std::vector<double>& u,
                const std::vector<Order>& orders, int max_sweeps) {
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    bool moved = false;
    for (const Order& c : orders) {
      const double deficit = (base[c.back] + u[c.back] + c.gap) - (base[c.front] + u[c.front]);
      if (deficit <= kOrderDeficit) continue;
      // A little past the target, so the sweep ends instead of creeping up to it.
      base[c.front] += 0.51 * deficit;
      base[c.back] -= 0.51 * deficit;
      moved = true;
    }
    if (!moved) return true;
  }
  return false;
}

// Relaxes the kinks of the embedding's piecewise-harmonic depth: umbrella smoothing of the
// base, each step followed by pushing every pair that came out of order (on z = base + u)
// back apart symmetrically. Converges toward the smoothest base that keeps the order; the
// iteration count bounds the work (the caller's alpha loop guarantees the order anyway).
void smooth_base_keeping_order(std::vector<double>& base, const std::vector<double>& u,
                               const std::vector<std::vector<int>>& nbr,
                               const std::vector<Order>& orders, int iterations) {
  const size_t nv = base.size();
  std::vector<double> next(nv);
  for (int it = 0; it < iterations; ++it) {
    for (size_t v = 0; v < nv; ++v) {
      if (nbr[v].empty()) {
        next[v] = base[v];
        continue;
      }
      double mean = 0;
      for (int w : nbr[v]) mean += base[w];
      next[v] = 0.5 * base[v] + 0.5 * mean / static_cast<double>(nbr[v].size());
    }
    base.swap(next);
    push_apart(base, u, orders, 2);
  }
}

// Consecutive vertices of each site's stack, front first, where the embedding's depths
// part them.
std::vector<Order> site_orders(const Embedding& e, const std::vector<double>& base,
                               const std::vector<double>& u, const std::vector<bool>& on_fold,
                               double gap) {
  const int nv = static_cast<int>(base.size());
  std::vector<Order> orders;
  std::unordered_map<int, std::vector<int>> by_site;
  for (int v = 0; v < nv; ++v)
    if (static_cast<size_t>(v) < e.vertex_site.size() && e.vertex_site[v] >= 0)
      by_site[e.vertex_site[v]].push_back(v);
  for (auto& [site, vs] : by_site) {
    if (vs.size() < 2) continue;
    std::sort(vs.begin(), vs.end(), [&](int a, int b) { return base[a] > base[b]; });
    for (size_t i = 0; i + 1 < vs.size(); ++i) {
      if (base[vs[i]] - base[vs[i + 1]] <= 0) continue;  // the embedding put them together
      orders.push_back({vs[i], vs[i + 1], pair_gap(u[vs[i]], u[vs[i + 1]], gap),
                        on_fold[vs[i]] && on_fold[vs[i + 1]]});
    }
  }
  return orders;
}

std::vector<std::vector<int>> vertex_neighbours(int nv, const EdgeTable& t) {
  std::vector<std::vector<int>> nbr(nv);
  for (const auto& ed : t.edges) {
    nbr[ed[0]].push_back(ed[1]);
    nbr[ed[1]].push_back(ed[0]);
  }
  return nbr;
}

std::vector<PairBound> bounds_of(const std::vector<Order>& pairs, const std::vector<double>& u,
                                 bool relaxed) {
  std::vector<PairBound> b;
  b.reserve(pairs.size());
  for (const Order& c : pairs) b.push_back({c.front, c.back, base_bound(c, u, relaxed)});
  return b;
}

// The stacks' bounds again, continuous where the inflation decides the order (see
// kBaseSpanLever): kept where the first base has been tilted about stiff pairs. A base
// within the embedding's own depths has not been (every tilted one spans 1.6x or more).
void prefer_continuous_bounds(const TriMesh& m, const EdgeTable& t, const std::vector<double>& base,
                              const std::vector<double>& u, double gap,
                              const ThinPlateBaseOptions& to, std::vector<double>& smooth,
                              std::vector<PairBound>& bounds, std::vector<Order>& orders) {
  std::vector<Order> continuous = orders;
  for (Order& c : continuous) c.gap = continuous_pair_gap(u[c.front], u[c.back], gap, c.two_folds);
  std::vector<PairBound> relaxed = bounds_of(continuous, u, true);
  const bool differ =
      !std::equal(relaxed.begin(), relaxed.end(), bounds.begin(), bounds.end(),
                  [](const PairBound& a, const PairBound& b) { return a.min_diff == b.min_diff; });
  if (differ && span(smooth) > span(base)) {
    std::vector<double> again = thin_plate_base(m, t, base, relaxed, to);
    if (span(smooth) > kBaseSpanLever * span(again)) {
      smooth.swap(again);
      bounds.swap(relaxed);
      orders.swap(continuous);
    }
  }
}

// Next to cusps the lip's two folds apart in depth as the cusp's model has them, where
// the smooth base leaves them closer; kept only if every stack still comes out in order
// (the extra bounds take active-set rounds from the stacks' own).
void add_cusp_lips(const Embedding& e, const EdgeTable& t, const Patches& patches,
                   const std::vector<double>& base, const std::vector<double>& u,
                   const std::vector<Order>& orders, const ThinPlateBaseOptions& to,
                   std::vector<double>& smooth, std::vector<PairBound>& bounds) {
  CuspLipOptions lo;
  lo.scale = 0;
  for (double x : u) lo.scale = std::max(lo.scale, std::abs(x));
  const std::vector<PairBound> lips = cusp_lip_bounds(e, t, patches, lo);
  bool short_lip = false;
  for (const PairBound& b : lips)
    short_lip = short_lip || smooth[b.front] - smooth[b.back] < b.min_diff;
  if (short_lip) {
    bounds.insert(bounds.end(), lips.begin(), lips.end());
    std::vector<double> with_lips = thin_plate_base(e.mesh, t, base, bounds, to);
    // A lip's depth is local (see kLipLever).
    double deepest = 0, moved = 0;
    for (const PairBound& b : lips) deepest = std::max(deepest, b.min_diff);
    for (size_t v = 0; v < smooth.size(); ++v)
      moved = std::max(moved, std::abs(with_lips[v] - smooth[v]));
    if (moved <= kLipLever * deepest && push_apart(with_lips, u, orders, 400))
      smooth.swap(with_lips);
  }
}

// The thin-plate base under the stacks' order (and the cusp lips'); `orders` become the
// continuous ones where their bounds are kept.
std::vector<double> thin_plate_keeping_order(const Embedding& e, const EdgeTable& t,
                                             const Patches& patches,
                                             const std::vector<double>& base,
                                             const std::vector<double>& u,
                                             std::vector<Order>& orders, double gap,
                                             const EmbeddingOrderOptions& o) {
  // On z = base + u: base[front] - base[back] >= gap + u[back] - u[front]; aimed a little
  // past, so a round limit's residual rarely needs the push-apart below.
  ThinPlateBaseOptions to;
  to.pull_length = o.pull_length;
  to.max_rounds = o.thin_plate_rounds;
  to.margin = 0.02 * gap;
  std::vector<PairBound> bounds = bounds_of(orders, u, false);
  std::vector<double> smooth = thin_plate_base(e.mesh, t, base, bounds, to);
  prefer_continuous_bounds(e.mesh, t, base, u, gap, to, smooth, bounds, orders);
  add_cusp_lips(e, t, patches, base, u, orders, to, smooth, bounds);
  return smooth;
}

// Spreads each reduction smoothly to the neighbours (only ever lowering alpha), so the
// flattened spot blends into the round surface instead of forming a pit.
void spread_reductions(std::vector<double>& alpha, const std::vector<std::vector<int>>& nbr) {
  const int nv = static_cast<int>(alpha.size());
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<double> next = alpha;
    for (int v = 0; v < nv; ++v) {
      if (nbr[v].empty()) continue;
      double mean = 0;
      for (int w : nbr[v]) mean += alpha[w];
      mean /= static_cast<double>(nbr[v].size());
      next[v] = std::min(alpha[v], 0.5 * (alpha[v] + mean));
    }
    alpha.swap(next);
  }
}

// Rounds scaling the inflation down at out-of-order pairs; true when a round finds every
// pair in order. `rounds` counts the rounds that lowered alpha.
bool lower_inflation(std::vector<double>& alpha, const std::vector<double>& base,
                     const std::vector<double>& u, const std::vector<Order>& orders,
                     const std::vector<std::vector<int>>& nbr, int max_rounds, int& rounds) {
  auto z = [&](int v) { return base[v] + alpha[v] * u[v]; };
  bool clean = false;
  for (; rounds < max_rounds && !clean; ++rounds) {
    clean = true;
    for (const Order& c : orders) {
      if (z(c.back) + c.gap <= z(c.front)) continue;
      clean = false;
      // Scale both inflation terms by the factor that just restores the order.
      const double d = alpha[c.back] * u[c.back] - alpha[c.front] * u[c.front];
      const double room = base[c.front] - base[c.back] - c.gap;  // >= 0 by the gap choice
      const double s = d > 0 ? std::clamp(room / d, 0.0, 1.0) * 0.95 : 0.0;
      alpha[c.front] *= s;
      alpha[c.back] *= s;
    }
    if (clean) break;
    spread_reductions(alpha, nbr);
  }
  return clean;
}

// Last resort, still an embedding: the plain (scaled) embedding depths.
void drop_inflation_out_of_order(std::vector<double>& alpha, const std::vector<double>& base,
                                 const std::vector<double>& u, const std::vector<Order>& orders) {
  auto z = [&](int v) { return base[v] + alpha[v] * u[v]; };
  for (const Order& c : orders)
    if (z(c.back) + c.gap > z(c.front)) alpha[c.front] = alpha[c.back] = 0;
  bool ok = true;
  for (const Order& c : orders) ok = ok && z(c.back) < z(c.front);
  if (!ok) std::fill(alpha.begin(), alpha.end(), 0.0);
}
}  // namespace

LiftResult lift_by_embedding_order(const Embedding& e, const EdgeTable& t, const LiftResult& lift,
                                   double base_scale, double gap, int max_rounds,
                                   int smoothing_iterations) {
  EmbeddingOrderOptions o;
  o.max_rounds = max_rounds;
  o.smoothing_iterations = smoothing_iterations;
  return lift_by_embedding_order(e, t, lift, base_scale, gap, o);
}

LiftResult lift_by_embedding_order(const Embedding& e, const EdgeTable& t, const LiftResult& lift,
                                   double base_scale, double gap, const EmbeddingOrderOptions& o) {
  const int max_rounds = o.max_rounds;
  const TriMesh& m = e.mesh;
  const int nv = static_cast<int>(m.vertices.size());
  std::vector<double> base(nv), alpha(nv, 1.0);
  for (int v = 0; v < nv; ++v) base[v] = base_scale * m.vertices[v][2];
  const std::vector<double>& u = lift.height;

  const Patches patches = fold_patches(e, t);
  std::vector<Order> orders = site_orders(e, base, u, patches.vertex_on_fold, gap);
  const std::vector<std::vector<int>> nbr = vertex_neighbours(nv, t);
  LiftResult r = lift;
  r.rounds = 0;
  bool clean = false;
  if (o.thin_plate || o.smoothing_iterations > 0) {
    std::vector<double> smooth = base;
    if (o.thin_plate)
      smooth = thin_plate_keeping_order(e, t, patches, base, u, orders, gap, o);
    else
      smooth_base_keeping_order(smooth, u, nbr, orders, o.smoothing_iterations);
    clean = push_apart(smooth, u, orders, 400);
    if (clean) base.swap(smooth);  // full inflation everywhere (alpha = 1)
  }
  // Otherwise the embedding's own depths, with the inflation scaled down where it would break
  // them; this needs room for each pair's gap in the base alone.
  if (!clean)
    for (Order& c : orders)
      c.gap = std::min(c.gap, 0.5 * std::max(0.0, base[c.front] - base[c.back]));
  if (!clean) clean = lower_inflation(alpha, base, u, orders, nbr, max_rounds, r.rounds);
  if (!clean) drop_inflation_out_of_order(alpha, base, u, orders);
  auto z = [&](int v) { return base[v] + alpha[v] * u[v]; };
  double worst = 0;
  for (const Order& c : orders) worst = std::max(worst, z(c.back) - z(c.front));
  r.max_order_violation = std::max(0.0, worst);
  r.mesh = m;
  r.height.assign(nv, 0.0);
  r.base = base;
  for (int v = 0; v < nv; ++v) {
    r.height[v] = alpha[v] * u[v];
    r.mesh.vertices[v][2] = base[v] + r.height[v];
    // k sigma sqrt(h) = alpha u: the scaled term stays a square root at the folds.
    if (static_cast<size_t>(v) < r.h.size()) r.h[v] *= alpha[v] * alpha[v];
  }
  return r;
}

}  // namespace smoothsketch::surface
