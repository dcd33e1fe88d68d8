// SPDX-License-Identifier: GPL-3.0-or-later
#include "completion/pairs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "completion/energy.hpp"
#include "labeling/arrangement.hpp"

namespace smoothsketch::completion {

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
  std::vector<std::vector<Vec2>> energy_pieces;  // 16-segment samples of each arc
  std::vector<std::vector<Vec2>> pieces;         // geometry samples of each arc
};

void add_arc(Built& b, Vec2 p0, Vec2 d0, Vec2 p1, Vec2 d1, double handle) {
  const Bezier bz = elastica_bezier(p0, d0, p1, d1, handle);
  b.energy_pieces.push_back(sample(bz, kEnergySamples));
  b.pieces.push_back(sample(bz, segments_for(norm(p1 - p0))));
}

HiddenPath finish(const Built& b, int e, int s, PathKind kind, double angle) {
  HiddenPath p;
  p.from_endpoint = e, p.to_endpoint = s, p.kind = kind;
  for (size_t k = 0; k < b.pieces.size(); ++k) {
    const auto& P = b.pieces[k];
    if (k > 0) p.hidden_cusps.push_back(static_cast<int>(p.points.size()) - 1);
    p.points.insert(p.points.end(), P.begin() + (k == 0 ? 0 : 1), P.end());
  }
  p.e_curve = curve_energy(b.energy_pieces);
  p.e_endpoints = endpoint_energy(angle);
  p.energy = p.e_curve + p.e_endpoints;
  return p;
}

// Generic placement: away from every other endpoint, and not crossing the strokes it leaves
// from right at the endpoint (which a too small opening angle would cause).
// A cusp of an oriented contour turns LEFT by more than a right angle (its wedge is on the left
// of both branches, docs/design.md 2.2).
bool cusp_turn_ok(Vec2 tin, Vec2 tout) { return cross(tin, tout) > 0 && dot(tin, tout) < 0; }

bool admissible(const HiddenPath& p, const PathContext& ctx) {
  const auto& eps = *ctx.endpoints;
  const auto& P = p.points;
  for (int k : p.hidden_cusps)
    if (k <= 0 || k + 1 >= static_cast<int>(P.size()) ||
        !cusp_turn_ok(P[k] - P[k - 1], P[k + 1] - P[k]))
      return false;
  if (!eps[p.from_endpoint].info.is_t &&
      !cusp_turn_ok(eps[p.from_endpoint].stroke_tangent, P[1] - P[0]))
    return false;
  if (!eps[p.to_endpoint].info.is_t &&
      !cusp_turn_ok(P.back() - P[P.size() - 2], eps[p.to_endpoint].stroke_tangent))
    return false;
  if (ctx.outer)
    for (size_t i = 1; i + 1 < P.size(); ++i)
      if (ctx.outer->outer(P[i])) return false;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (Vec2 q : P)
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  const double c = ctx.endpoint_clearance, c2 = c * c;
  for (const auto& g : eps) {
    if (g.info.endpoint == p.from_endpoint || g.info.endpoint == p.to_endpoint) continue;
    const Vec2 q = g.info.position;
    if (q.x < x0 - c || q.x > x1 + c || q.y < y0 - c || q.y > y1 + c) continue;
    for (size_t i = 0; i + 1 < P.size(); ++i)
      if (point_segment_distance2(q, P[i], P[i + 1]) < c2) return false;
  }
  // Self-overlap or a crossing with the own strokes within a short distance of the endpoints.
  for (int end : {p.from_endpoint, p.to_endpoint}) {
    const auto& g = eps[end];
    if (g.info.is_t) continue;
    const auto& S = ctx.sketch->strokes[g.stroke].points;
    const Vec2 tip = g.info.position;
    for (size_t i = 0; i + 1 < p.points.size(); ++i) {
      const Vec2 a = p.points[i], b = p.points[i + 1];
      if (dot(a - tip, a - tip) > 0.08 * 0.08) continue;
      for (size_t j = 0; j + 1 < S.size(); ++j) {
        const Vec2 c = S[j], d = S[j + 1];
        if (a == c || a == d || b == c || b == d) continue;
        if (dot(c - tip, c - tip) > 0.12 * 0.12) continue;
        const double den = cross(b - a, d - c);
        if (std::abs(den) < 1e-18) continue;
        const double t = cross(c - a, d - c) / den, u = cross(c - a, b - a) / den;
        if (t >= 0 && t <= 1 && u >= 0 && u <= 1) return false;
      }
    }
  }
  return true;
}

std::vector<PathOption> build(int e, int s, const PathContext& ctx, double opening, double handle,
                              std::optional<MeetingPoint>& meeting) {
  const auto& E = (*ctx.endpoints)[e];
  const auto& S = (*ctx.endpoints)[s];
  const Vec2 pe = E.info.position, ps = S.info.position;
  const Vec2 ge = geom_dir(E, opening), gs = geom_dir(S, opening);
  const Vec2 te = E.info.tangent, ts = S.info.tangent;
  const double D = norm(ps - pe);
  std::vector<PathOption> out;
  if (D < 1e-9) return out;
  if (E.info.is_t == S.info.is_t) {
    {  // the paper's single arc
      Built b;
      add_arc(b, pe, ge, ps, gs, handle);
      out.push_back({finish(b, e, s, PathKind::Arc, angle_between(te, ts)), 0});
    }
    if (E.info.is_t) {
      // Fig. 13 back leg: up past each T to a hidden cusp, the cusps joined by a U.
      const Vec2 h1 = pe + 0.5 * D * te, h2 = ps - 0.5 * D * ts;
      const Vec2 l1 = leave_cusp(te, opening), a2 = arrive_for_leave(ts, opening);
      Built b;
      add_arc(b, pe, ge, h1, te, handle);
      add_arc(b, h1, l1, h2, a2, handle);
      add_arc(b, h2, ts, ps, gs, handle);
      out.push_back({finish(b, e, s, PathKind::TwoCuspsU, angle_between(te, ts)),
                     2 * ctx.extra_cusp_penalty});
    }
    if (!E.info.is_t) {
      // A torus seen nearly edge-on: the far side of the hole, behind, through two hidden cusps.
      const Vec2 m = left_normal(normalized(pe - ps));
      const Vec2 h1 = pe + 0.3 * D * m, h2 = ps + 0.3 * D * m;
      Built b;
      add_arc(b, pe, ge, h1, arrive_for_leave(te, opening), handle);
      add_arc(b, h1, te, h2, ts, handle);
      add_arc(b, h2, leave_cusp(ts, opening), ps, gs, handle);
      out.push_back({finish(b, e, s, PathKind::TwoCuspsTorus, angle_between(te, ts)),
                     2 * ctx.extra_cusp_penalty});
    }
  } else {
    // T<->cusp: through the most likely hidden cusp of the two random walks.
    // The meeting point is computed once per pair (with the default opening) and reused by the
    // genericity variants.
    if (!meeting) meeting = most_likely_meeting(pe, ge, ps, -1.0 * gs, ctx.walk, true);
    const MeetingPoint h = *meeting;
    if (h.found) {
      Built b;
      add_arc(b, pe, ge, h.position, h.direction, handle);
      add_arc(b, h.position, leave_cusp(h.direction, opening), ps, gs, handle);
      out.push_back({finish(b, e, s, PathKind::ThroughCusp, angle_between(te, -1.0 * ts)), 0});
    }
  }
  return out;
}

}  // namespace

std::vector<PathOption> path_options(int e, int s, const PathContext& ctx) {
  std::vector<PathOption> out;
  // Open the cusps wider only when the default opening crosses the own stroke.
  // Only when the paper's geometry is not generic (crosses its own stroke at a cusp, or runs
  // through another endpoint): open the cusps wider, then vary the handles slightly.
  std::vector<bool> wanted(4, false), done(4, false);
  bool first = true;
  std::optional<MeetingPoint> meeting;
  for (double handle : {1.0 / 3, 0.3, 0.37, 0.27, 0.42})
    for (double f : {1.0, 1.25, 1.5, 0.6}) {  // 10, 12.5, 15, 6 degrees by default
      if (!first && done == wanted) break;
      for (auto& o : build(e, s, ctx, ctx.opening * f, handle, meeting)) {
        const int k = static_cast<int>(o.path.kind);
        if (first) wanted[k] = true;
        if (!done[k] && admissible(o.path, ctx)) done[k] = true, out.push_back(std::move(o));
      }
      first = false;
    }
  std::sort(out.begin(), out.end(),
            [](const PathOption& a, const PathOption& b) { return a.score() < b.score(); });
  return out;
}

}  // namespace smoothsketch::completion

namespace smoothsketch {
const char* path_kind_name(PathKind k) { return completion::path_kind_name_impl(k); }
}  // namespace smoothsketch
