// SPDX-License-Identifier: GPL-3.0-or-later
#include "pairs.hpp"
#include "bounds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include "compass_search.hpp"
#include "energy.hpp"

namespace smoothsketch::completion {

namespace {
// Two segments whose directions' cross product is below this (normalized frame) are parallel:
// they do not cross.
constexpr double kParallelCross = 1e-18;
// The two endpoints of a pair closer than this (normalized frame) coincide: no path joins them.
constexpr double kCoincidentEndpoints = 1e-9;
// Widens the disc searched for strokes near a path segment, so one touching its rim is seen.
constexpr double kNearSlack = 1e-9;
}  // namespace

const char* path_kind_name_impl(PathKind k) {
  switch (k) {
    case PathKind::Arc: return "arc";
    case PathKind::ThroughCusp: return "through-hidden-cusp";
    case PathKind::TwoCuspsU: return "two-hidden-cusps-u";
    case PathKind::TwoCuspsTorus: return "two-hidden-cusps-torus";
  }
  return "?";
}

std::vector<EndpointGeom> endpoint_table(const PreparedSketch& sketch) {
  std::vector<EndpointGeom> out;
  for (size_t i = 0; i < sketch.endpoints.size(); ++i) {
    const Endpoint& ep = sketch.endpoints[i];
    EndpointGeom g;
    g.stroke = ep.stroke;
    g.stroke_tangent = normalized(ep.tangent);
    CompletionEndpoint& c = g.info;
    c.endpoint = static_cast<int>(i);
    c.is_end = !ep.is_start;
    c.is_t = ep.kind == EndpointKind::TJunction;
    c.position = ep.position;
    const Vec2 t = g.stroke_tangent;
    // docs/design.md 3.2: ray into the hidden curve and its oriented tangent.
    if (c.is_t) {
      c.ray = c.is_end ? t : -1.0 * t;
      c.tangent = t;
      c.hidden_label = 2;
    } else {
      c.ray = c.is_end ? -1.0 * t : t;
      c.tangent = -1.0 * t;
      c.hidden_label = 1;
    }
    out.push_back(g);
  }
  return out;
}

namespace {
// A cusp of an oriented contour turns LEFT by more than a right angle (its wedge is on the left
// of both branches, docs/design.md 2.2).
bool cusp_turn_ok(Vec2 tin, Vec2 tout) { return cross(tin, tout) > 0 && dot(tin, tout) < 0; }
}  // namespace

// Generic placement: away from every other endpoint, and not crossing the strokes it leaves
// from right at the endpoint (which a too small opening angle would cause).
bool admissible(const HiddenPath& path, const PathContext& ctx) {
  const auto& eps = *ctx.endpoints;
  const auto& P = path.points;
  for (int k : path.hidden_cusps)
    if (k <= 0 || k + 1 >= static_cast<int>(P.size()) ||
        !cusp_turn_ok(P[k] - P[k - 1], P[k + 1] - P[k]))
      return false;
  if (!eps[path.from_endpoint].info.is_t &&
      !cusp_turn_ok(eps[path.from_endpoint].stroke_tangent, P[1] - P[0]))
    return false;
  if (!eps[path.to_endpoint].info.is_t &&
      !cusp_turn_ok(P.back() - P[P.size() - 2], eps[path.to_endpoint].stroke_tangent))
    return false;
  if (ctx.outer)
    for (size_t i = 1; i + 1 < P.size(); ++i)
      if (ctx.outer->outer(P[i])) return false;
  const core_detail::Bounds2 box = core_detail::bounds(P);
  const double x0 = box.x0, y0 = box.y0, x1 = box.x1, y1 = box.y1;
  const double c = ctx.endpoint_clearance, c2 = c * c;
  for (const auto& g : eps) {
    if (g.info.endpoint == path.from_endpoint || g.info.endpoint == path.to_endpoint) continue;
    const Vec2 q = g.info.position;
    if (q.x < x0 - c || q.x > x1 + c || q.y < y0 - c || q.y > y1 + c) continue;
    for (size_t i = 0; i + 1 < P.size(); ++i)
      if (point_segment_distance2(q, P[i], P[i + 1]) < c2) return false;
  }
  // Self-overlap or a crossing with the own strokes within a short distance of the endpoints.
  for (int end : {path.from_endpoint, path.to_endpoint}) {
    const auto& g = eps[end];
    if (g.info.is_t) continue;
    const auto& S = ctx.sketch->strokes[g.stroke].points;
    const Vec2 tip = g.info.position;
    for (size_t i = 0; i + 1 < path.points.size(); ++i) {
      const Vec2 a = path.points[i], b = path.points[i + 1];
      if (dot(a - tip, a - tip) > 0.08 * 0.08) continue;
      for (size_t j = 0; j + 1 < S.size(); ++j) {
        const Vec2 c = S[j], d = S[j + 1];
        if (a == c || a == d || b == c || b == d) continue;
        if (dot(c - tip, c - tip) > 0.12 * 0.12) continue;
        const double den = cross(b - a, d - c);
        if (std::abs(den) < kParallelCross) continue;
        const double t = cross(c - a, d - c) / den, u = cross(c - a, b - a) / den;
        if (t >= 0 && t <= 1 && u >= 0 && u <= 1) return false;
      }
    }
  }
  return true;
}

namespace {

int segments_for(double chord) {
  return std::clamp(static_cast<int>(std::ceil(chord * 1.4 / 0.01)), 16, 400);
}

// Hidden polyline direction at the endpoint (leaving at E, arriving at S), opened at cusps.
Vec2 geom_dir(const EndpointGeom& g, double opening) {
  const Vec2 t = g.stroke_tangent;
  if (g.info.is_t) return t;
  if (g.info.is_end) return leave_cusp(t, opening);  // visible arrives with t
  return rotate(t, -(std::numbers::pi - opening));   // leave_cusp(result) == t
}

Vec2 arrive_for_leave(Vec2 leave, double opening) {
  return rotate(leave, -(std::numbers::pi - opening));
}

struct Built {
  bool geometry = true;                   // false: the energy only (a search's probe)
  double length = 0, turning = 0;         // E_curve's sums over 16-segment samples of each arc
  std::vector<std::vector<Vec2>> pieces;  // geometry samples of each arc
};

void add_arc(Built& b, Vec2 p0, Vec2 d0, Vec2 p1, Vec2 d1, double handle) {
  const Bezier bz = elastica_bezier(p0, d0, p1, d1, handle);
  add_curve_terms(bz, kEnergySamples, b.length, b.turning);
  if (b.geometry) b.pieces.push_back(sample(bz, segments_for(norm(p1 - p0))));
}

HiddenPath finish(const Built& b, int e, int s, PathKind kind, double angle) {
  HiddenPath p;
  p.from_endpoint = e;
  p.to_endpoint = s;
  p.kind = kind;
  for (size_t k = 0; k < b.pieces.size(); ++k) {
    const auto& P = b.pieces[k];
    if (k > 0) p.hidden_cusps.push_back(static_cast<int>(p.points.size()) - 1);
    p.points.insert(p.points.end(), P.begin() + (k == 0 ? 0 : 1), P.end());
  }
  p.e_curve = std::exp(b.length) * b.turning;
  p.e_endpoints = endpoint_energy(angle);
  p.energy = p.e_curve + p.e_endpoints;
  return p;
}

// The geometry of one E -> S pair that every path kind starts from.
struct Pair {
  int e, s;
  const EndpointGeom& E;
  const EndpointGeom& S;
  Vec2 pe, ps, te, ts;
  double D;
  Pair(int e_, int s_, const PathContext& ctx)
      : e(e_),
        s(s_),
        E((*ctx.endpoints)[e_]),
        S((*ctx.endpoints)[s_]),
        pe(E.info.position),
        ps(S.info.position),
        te(E.info.tangent),
        ts(S.info.tangent),
        D(norm(ps - pe)) {}
};

// The paper's single arc, or (with a bend) two arcs joined smoothly at `bend` heading `dir`.
HiddenPath arc_path(const Pair& p, double opening, double handle, const Vec2* bend = nullptr,
                    Vec2 dir = {}, bool geometry = true) {
  const Vec2 ge = geom_dir(p.E, opening), gs = geom_dir(p.S, opening);
  Built b;
  b.geometry = geometry;
  if (bend) {
    add_arc(b, p.pe, ge, *bend, dir, handle);
    add_arc(b, *bend, dir, p.ps, gs, handle);
    HiddenPath h = finish(b, p.e, p.s, PathKind::Arc, angle_between(p.te, p.ts));
    h.hidden_cusps.clear();  // the joint is smooth, not a cusp
    return h;
  }
  add_arc(b, p.pe, ge, p.ps, gs, handle);
  return finish(b, p.e, p.s, PathKind::Arc, angle_between(p.te, p.ts));
}

// Fig. 13 back leg: on past each T to a hidden cusp (legs a and b, in units of the pair's
// distance), the cusps joined by a U.
HiddenPath u_path(const Pair& p, double opening, double handle, double a, double b) {
  const Vec2 ge = geom_dir(p.E, opening), gs = geom_dir(p.S, opening);
  const Vec2 h1 = p.pe + a * p.D * p.te, h2 = p.ps - b * p.D * p.ts;
  const Vec2 l1 = leave_cusp(p.te, opening), a2 = arrive_for_leave(p.ts, opening);
  Built bt;
  add_arc(bt, p.pe, ge, h1, p.te, handle);
  add_arc(bt, h1, l1, h2, a2, handle);
  add_arc(bt, h2, p.ts, p.ps, gs, handle);
  return finish(bt, p.e, p.s, PathKind::TwoCuspsU, angle_between(p.te, p.ts));
}

// A torus seen nearly edge-on: the far side of the hole, behind, through two hidden cusps set
// off the chord to its left by a and b (in units of the pair's distance).
HiddenPath torus_path(const Pair& p, double opening, double handle, double a, double b) {
  const Vec2 ge = geom_dir(p.E, opening), gs = geom_dir(p.S, opening);
  const Vec2 m = left_normal(normalized(p.pe - p.ps));
  const Vec2 h1 = p.pe + a * p.D * m, h2 = p.ps + b * p.D * m;
  Built bt;
  add_arc(bt, p.pe, ge, h1, arrive_for_leave(p.te, opening), handle);
  add_arc(bt, h1, p.te, h2, p.ts, handle);
  add_arc(bt, h2, leave_cusp(p.ts, opening), p.ps, gs, handle);
  return finish(bt, p.e, p.s, PathKind::TwoCuspsTorus, angle_between(p.te, p.ts));
}

// T <-> cusp through the hidden cusp `h`.
HiddenPath through_cusp_path(const Pair& p, double opening, double handle, const MeetingPoint& h) {
  const Vec2 ge = geom_dir(p.E, opening), gs = geom_dir(p.S, opening);
  Built b;
  add_arc(b, p.pe, ge, h.position, h.direction, handle);
  add_arc(b, h.position, leave_cusp(h.direction, opening), p.ps, gs, handle);
  return finish(b, p.e, p.s, PathKind::ThroughCusp, angle_between(p.te, -1.0 * p.ts));
}

// The cusp openings (factors of the default) and handle lengths tried, in order, when the
// paper's geometry is not generic (crosses its own stroke at a cusp, or runs through another
// endpoint).
constexpr double kOpeningFactors[] = {1.0, 1.25, 1.5, 0.6};
constexpr double kHandles[] = {1.0 / 3, 0.3, 0.37, 0.27, 0.42};

// The first admissible variant of a path with fixed free parameters.
template <class Make>
std::optional<HiddenPath> first_admissible(const PathContext& ctx, Make&& make) {
  for (double handle : kHandles)
    for (double f : kOpeningFactors) {
      HiddenPath h = make(ctx.opening * f, handle);
      if (admissible(h, ctx)) return h;
    }
  return std::nullopt;
}

// A two-cusp path at the rule's offsets (a, b), at the first cusp opening that admits it.
// Offsets that minimize the energy make shorter legs whose U leaves the occluder, which the
// labeling then rejects; the rule keeps the hidden cusps well behind it.
template <class Make>
std::optional<HiddenPath> two_cusp_path(const PathContext& ctx, Make&& make, double a, double b) {
  for (double f : kOpeningFactors) {
    HiddenPath h = make(ctx.opening * f, 1.0 / 3, a, b);
    if (admissible(h, ctx)) return h;
  }
  return std::nullopt;
}

// A single arc that leaves the admissible region, bent through the point and heading that
// minimize the paper's energy among admissible two-arc paths.
std::optional<HiddenPath> bent_arc(const Pair& p, const PathContext& ctx) {
  const Vec2 mid = 0.5 * (p.pe + p.ps), u = (1 / p.D) * (p.ps - p.pe), v = left_normal(u);
  auto make = [&](const std::array<double, 3>& x, bool geometry) {
    const Vec2 w = mid + p.D * x[0] * u + p.D * x[1] * v;
    return arc_path(p, ctx.opening, 1.0 / 3, &w, {std::cos(x[2]), std::sin(x[2])}, geometry);
  };
  auto objective = [&](const std::array<double, 3>& x, double bound) -> double {
    const double probe = make(x, false).energy;
    if (probe >= bound) return probe;
    return admissible(make(x, true), ctx) ? probe : INFINITY;
  };
  struct State {
    double energy;
    std::array<double, 3> x;
  };
  std::vector<State> grid;
  const int g = 5, nphi = 8;
  for (int iy = 0; iy < g; ++iy)
    for (int ix = 0; ix < g; ++ix)
      for (int k = 0; k < nphi; ++k) {
        const std::array<double, 3> x{-1.5 + 3.0 * ix / (g - 1), -1.5 + 3.0 * iy / (g - 1),
                                      2 * std::numbers::pi * k / nphi};
        grid.push_back({make(x, false).energy, x});
      }
  std::stable_sort(grid.begin(), grid.end(),
                   [](const State& a, const State& b) { return a.energy < b.energy; });
  std::optional<HiddenPath> best;
  double best_energy = INFINITY;
  int seeds = 0, tested = 0;
  for (const State& st : grid) {
    if (seeds == 3 || tested == kMaxSeedTests) break;
    std::array<double, 3> x = st.x;
    ++tested;
    const double e0 = objective(x, INFINITY);
    if (!std::isfinite(e0)) continue;
    ++seeds;
    const double e = compass_search(objective, x, e0, {0.25, 0.25, 0.25}, 6, 6);
    if (e < best_energy) {
      best_energy = e;
      best = make(x, true);
    }
  }
  return best;
}

}  // namespace

double arc_energy_estimate(int e, int s, const PathContext& ctx) {
  const Pair p(e, s, ctx);
  if (p.D < kCoincidentEndpoints) return INFINITY;
  const Vec2 ge = geom_dir(p.E, ctx.opening), gs = geom_dir(p.S, ctx.opening);
  Built b;
  b.geometry = false;
  add_arc(b, p.pe, ge, p.ps, gs, 1.0 / 3);
  return finish(b, e, s, PathKind::Arc, angle_between(p.te, p.ts)).energy;
}

MeetingPoint free_hidden_cusp(int e, int s, const PathContext& ctx) {
  const Pair p(e, s, ctx);
  const Vec2 ge = geom_dir(p.E, ctx.opening), gs = geom_dir(p.S, ctx.opening);
  return most_likely_meeting(p.pe, ge, p.ps, -1.0 * gs, ctx.walk, true);
}

HiddenPath through_hidden_cusp(int e, int s, const PathContext& ctx, const MeetingPoint& h) {
  return through_cusp_path(Pair(e, s, ctx), ctx.opening, 1.0 / 3, h);
}

namespace {
std::vector<core_detail::Polyline> stroke_lines(const PreparedSketch& s) {
  std::vector<core_detail::Polyline> out;
  for (const auto& st : s.strokes) out.push_back(st.points);
  return out;
}
std::vector<bool> stroke_closed(const PreparedSketch& s) {
  std::vector<bool> out;
  for (const auto& st : s.strokes) out.push_back(st.closed);
  return out;
}
}  // namespace

// Cells of 0.02 in the [-1,1]^2 frame: about one resampled segment each.
VisibleStrokes::VisibleStrokes(const PreparedSketch& sketch)
    : lines(stroke_lines(sketch)), closed(stroke_closed(sketch)), grid(lines, closed, 0.02) {}

bool crosses_visible(const HiddenPath& path, const PathContext& ctx) {
  if (!ctx.strokes) return false;
  const auto& P = path.points;
  bool hit = false;
  for (size_t i = 1; i + 2 < P.size() && !hit; ++i) {
    const Vec2 a = P[i], b = P[i + 1];
    ctx.strokes->visit_near(
        0.5 * (a + b), 0.5 * norm(b - a) + kNearSlack, [&](core_detail::SegmentRef r) {
          Vec2 x;
          hit = hit || core_detail::segment_contact(a, b, ctx.strokes->a(r), ctx.strokes->b(r),
                                                    &x) == core_detail::Contact::Cross;
        });
  }
  return hit;
}

std::vector<PathOption> path_options(int e, int s, const PathContext& ctx) {
  std::vector<PathOption> out;
  const Pair p(e, s, ctx);
  if (p.D < kCoincidentEndpoints) return out;
  const double two_cusps = 2 * ctx.extra_cusp_penalty;
  if (p.E.info.is_t == p.S.info.is_t) {
    auto arc = first_admissible(ctx, [&](double o, double h) { return arc_path(p, o, h); });
    if (!arc) arc = bent_arc(p, ctx);
    if (arc) out.push_back({std::move(*arc), 0});
    std::optional<HiddenPath> two;
    if (p.E.info.is_t)
      two = two_cusp_path(
          ctx, [&](double o, double h, double a, double b) { return u_path(p, o, h, a, b); }, 0.5,
          0.5);
    else
      two = two_cusp_path(
          ctx, [&](double o, double h, double a, double b) { return torus_path(p, o, h, a, b); },
          0.3, 0.3);
    if (two) out.push_back({std::move(*two), two_cusps});
  } else {
    // T <-> cusp: through the most likely hidden cusp of the two random walks; where that cusp
    // cannot be hidden, through the most likely one that can (paper figure 12).
    const Vec2 ge = geom_dir(p.E, ctx.opening), gs = geom_dir(p.S, ctx.opening);
    const MeetingSearch search(p.pe, ge, p.ps, -1.0 * gs, ctx.walk, true);
    const MeetingPoint h = search.most_likely();
    std::optional<HiddenPath> path;
    if (h.found)
      path = first_admissible(ctx,
                              [&](double o, double hd) { return through_cusp_path(p, o, hd, h); });
    if (path) {
      out.push_back({std::move(*path), 0});
    } else {
      // Hidden cusps behind no visible stroke first (the labeling rejects most crossings),
      // then any that can be hidden.
      for (bool behind_strokes : {false, true}) {
        auto hidable = [&](Vec2 pos, Vec2 dir) {
          // The hidden cusp is a point of the path: a cheap first test of admissible's own.
          if (ctx.outer && ctx.outer->outer(pos)) return false;
          const HiddenPath h = through_cusp_path(p, ctx.opening, 1.0 / 3, {pos, dir, 0, true});
          return admissible(h, ctx) && (behind_strokes || !crosses_visible(h, ctx));
        };
        for (const MeetingPoint& c : search.most_likely_admissible(hidable, 3))
          out.push_back({through_cusp_path(p, ctx.opening, 1.0 / 3, c), 0});
        if (!out.empty()) break;
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const PathOption& a, const PathOption& b) { return a.score() < b.score(); });
  return out;
}

}  // namespace smoothsketch::completion

namespace smoothsketch {
const char* path_kind_name(PathKind k) { return completion::path_kind_name_impl(k); }
}  // namespace smoothsketch
