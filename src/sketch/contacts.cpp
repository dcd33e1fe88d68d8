// SPDX-License-Identifier: GPL-3.0-or-later
// Consistency checks of the prepared strokes: no crossings, touches or overlaps except at
// T-junction points, and every T's stem on its occluder's right.
#include <algorithm>
#include <cmath>

#include "prepare_work.hpp"
#include "segment_grid.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch::sketch_detail {
namespace {
constexpr long long kMaxPairTests = 10'000'000;
// The smallest grid cell (world units, where the drawing spans 2): a positive size even for
// strokes whose segments have no length.
constexpr double kMinCell = 1e-9;

bool adjacent(const Work& w, SegmentRef s, SegmentRef t) {
  if (s.stroke != t.stroke) return false;
  const int m = segment_count(w.strokes[s.stroke], w.closed[s.stroke]);
  const int d = std::abs(s.index - t.index);
  return d == 1 || (w.closed[s.stroke] && d == m - 1);
}

double distance_to_stroke(const Polyline& p, bool closed, Vec2 q) {
  double d2 = INFINITY;
  for (int i = 0; i < segment_count(p, closed); ++i)
    d2 = std::min(d2, point_segment_distance2(q, p[i], p[(i + 1) % p.size()]));
  return std::sqrt(d2);
}

// Length of stroke s.stroke, walking both ways from segment s, that stays within eps of stroke
// `other`; *mid is the middle point of that run. Resampling and smoothing make two strokes drawn
// along one line cross at a shallow angle somewhere, so a crossing is looked at this way before
// it is reported: a long run means the strokes overlap along a segment.
double run_along(const Work& w, SegmentRef s, int other, double eps, Vec2* mid) {
  const Polyline& p = w.strokes[s.stroke];
  const bool closed = w.closed[s.stroke];
  const int n = static_cast<int>(p.size());
  auto near = [&](int i) {
    return distance_to_stroke(w.strokes[other], w.closed[other], p[i]) < eps;
  };
  std::vector<int> run;  // point indices in stroke order
  for (int i = s.index, steps = 0; steps < n && near(i); ++steps) {
    run.insert(run.begin(), i);
    if (!closed && i == 0) break;
    i = (i + n - 1) % n;
  }
  for (int i = (s.index + 1) % n, steps = 0; steps < n && near(i); ++steps) {
    if (!run.empty() && i == run.front()) break;  // went all the way round
    run.push_back(i);
    if (!closed && i == n - 1) break;
    i = (i + 1) % n;
  }
  double length = 0;
  for (std::size_t k = 1; k < run.size(); ++k) length += norm(p[run[k]] - p[run[k - 1]]);
  if (!run.empty()) *mid = p[run[run.size() / 2]];
  return length;
}
}  // namespace

void check_contacts(const Work& w, const std::vector<Endpoint>& endpoints) {
  std::vector<Vec2> t_points;
  for (const Endpoint& e : endpoints)
    if (e.kind == EndpointKind::TJunction)
      t_points.push_back(e.is_start ? w.strokes[e.stroke].front() : w.strokes[e.stroke].back());
  auto is_t_point = [&](Vec2 p) {
    return std::find(t_points.begin(), t_points.end(), p) != t_points.end();
  };

  double h = 0;
  for (std::size_t k = 0; k < w.strokes.size(); ++k) {
    const Polyline& p = w.strokes[k];
    for (int i = 0; i < segment_count(p, w.closed[k]); ++i)
      h = std::max(h, norm(p[(i + 1) % p.size()] - p[i]));
  }
  const SegmentGrid grid(w.strokes, w.closed, std::max(h, kMinCell));
  long long tests = 0;
  grid.visit_pairs([&](SegmentRef s, SegmentRef t) {
    if (++tests > kMaxPairTests)
      throw LimitError("the strokes are too dense to check for crossings", -1, -1,
                       "use fewer, less overlapping strokes");
    const Vec2 a0 = grid.a(s), a1 = grid.b(s), b0 = grid.a(t), b1 = grid.b(t);
    Vec2 x;
    const Contact c = segment_contact(a0, a1, b0, b1, &x);
    if (c == Contact::None) return;
    const bool same = s.stroke == t.stroke;
    const int ks = w.source[s.stroke], kt = w.source[t.stroke];
    if (c == Contact::Overlap)
      throw Error(
          same ? std::string(w.closed[s.stroke] ? "closed " : "") +
                     "stroke overlaps itself along a segment near " + w.where(x)
               : "overlaps stroke " + std::to_string(kt) + " along a segment near " + w.where(x),
          std::min(ks, kt), w.input_point(std::min(ks, kt), x),
          "strokes may not run along each other");
    if (c == Contact::Touch) {
      if (adjacent(w, s, t)) return;  // consecutive segments share their vertex
      const bool at_ends = (x == a0 || x == a1) && (x == b0 || x == b1);
      if (at_ends && is_t_point(x)) return;
    }
    Vec2 mid = x;
    if (!same && run_along(w, s, t.stroke, 0.25 * w.spacing, &mid) >= 3 * w.spacing)
      throw Error("overlaps stroke " + std::to_string(std::max(ks, kt)) + " along a segment near " +
                      w.where(mid),
                  std::min(ks, kt), w.input_point(std::min(ks, kt), mid),
                  "strokes may not run along each other");
    if (same)
      throw Error(std::string(w.closed[s.stroke] ? "closed stroke" : "stroke") +
                      " crosses itself at " + w.where(x),
                  ks, w.input_point(ks, x),
                  "a contour may not cross itself; split it where it passes behind itself");
    throw Error(std::string(c == Contact::Cross ? "crosses" : "touches") + " stroke " +
                    std::to_string(std::max(ks, kt)) + " without a T-junction at " + w.where(x),
                std::min(ks, kt), w.input_point(std::min(ks, kt), x),
                "visible strokes may only meet where one ends on the other; split the stroke that "
                "passes behind");
  });
}

void check_t_sides(const Work& w, const std::vector<Endpoint>& endpoints) {
  for (const Endpoint& e : endpoints) {
    if (e.kind != EndpointKind::TJunction) continue;
    const Polyline& o = w.strokes[e.occluder];
    const int n = static_cast<int>(o.size());
    const int v = e.occluder_point;
    const bool c = w.closed[e.occluder];
    const int prev = c ? (v + n - 1) % n : std::max(v - 1, 0);
    const int next = c ? (v + 1) % n : std::min(v + 1, n - 1);
    const Vec2 dir = normalized(o[next] - o[prev]);
    const double side = cross(dir, e.tangent);
    const bool ok = e.is_start ? side < 0 : side > 0;
    if (!ok)
      throw Error(std::string("T-junction at its ") + (e.is_start ? "start" : "end") + " near " +
                      w.where(e.position) + ": the stem lies on the left of stroke " +
                      std::to_string(w.source[e.occluder]) +
                      ", the occluder; a visible stem must be on the occluder's right",
                  w.source[e.stroke], w.input_point(w.source[e.stroke], e.position),
                  "reverse the occluder or the stem (the surface is on each stroke's left)");
  }
}

}  // namespace smoothsketch::sketch_detail
