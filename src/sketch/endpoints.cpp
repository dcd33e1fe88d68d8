// SPDX-License-Identifier: GPL-3.0-or-later
// Endpoint classification (T-junction or cusp) and snapping of T endpoints onto the occluder.
#include <algorithm>
#include <cmath>
#include <map>

#include "prepare_work.hpp"
#include "segment_grid.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch::sketch_detail {
namespace {
// An end nearer a stroke than this fraction of the snap tolerance lies on it: it runs into the
// stroke whatever its direction.
constexpr double kOnStroke = 1e-3;

std::vector<std::vector<double>> arc_lengths(const Work& w) {
  std::vector<std::vector<double>> cum(w.strokes.size());
  for (std::size_t k = 0; k < w.strokes.size(); ++k) {
    const Polyline& p = w.strokes[k];
    const int m = segment_count(p, w.closed[k]);
    cum[k].assign(m + 1, 0.0);
    for (int i = 0; i < m; ++i) cum[k][i + 1] = cum[k][i] + norm(p[(i + 1) % p.size()] - p[i]);
  }
  return cum;
}

double max_segment(const Work& w) {
  double h = 0;
  for (std::size_t k = 0; k < w.strokes.size(); ++k) {
    const Polyline& p = w.strokes[k];
    for (int i = 0; i < segment_count(p, w.closed[k]); ++i)
      h = std::max(h, norm(p[(i + 1) % p.size()] - p[i]));
  }
  return h;
}

// A segment of the endpoint's own stroke counts only when it is more than 3 tol away along
// the stroke (the bean's T is on its own stroke).
bool far_on_own(const std::vector<double>& cum, int seg, bool is_start, double tol) {
  return is_start ? cum[seg] > 3 * tol : cum[seg + 1] < cum.back() - 3 * tol;
}

struct Plan {
  int stroke = -1;
  bool is_start = false;
  int occluder = -1;
  Vec2 snap;
  int trim_seg = -1;  // overshoot: the stem segment where it crosses the occluder
};

struct Candidate {
  double dist = INFINITY;  // nearest distance
  Vec2 nearest;
  double ray = INFINITY;  // distance along the outward tangent to a hit
  Vec2 ray_point;
  double over_arc = -1;  // overshoot: arc length from the end back to the crossing
  Vec2 over_point;
  int over_seg = -1;
};

// The segments within `radius` of the end p of stroke k, once each, in stroke and index order;
// the stroke's own only where far along it (far_on_own).
std::vector<SegmentRef> segments_near(const SegmentGrid& grid,
                                      const std::vector<std::vector<double>>& cum, int k,
                                      bool is_start, Vec2 p, double radius, double tol) {
  std::vector<SegmentRef> near;
  grid.visit_near(p, radius, [&](SegmentRef s) {
    if (s.stroke == k && !far_on_own(cum[k], s.index, is_start, tol)) return;
    near.push_back(s);
  });
  std::sort(near.begin(), near.end(), [](SegmentRef a, SegmentRef b) {
    return a.stroke != b.stroke ? a.stroke < b.stroke : a.index < b.index;
  });
  near.erase(std::unique(near.begin(), near.end(),
                         [](SegmentRef a, SegmentRef b) {
                           return a.stroke == b.stroke && a.index == b.index;
                         }),
             near.end());
  return near;
}

// The stem's own last tol of arc length, for overshooting ends.
std::vector<int> tail_segments(const Polyline& P, const std::vector<std::vector<double>>& cum,
                               int k, bool is_start, double tol) {
  std::vector<int> tail;
  const int m = segment_count(P, false);
  const double L = cum[k].back();
  for (int i = 0; i < m; ++i)
    if (is_start ? cum[k][i] < tol : L - cum[k][i + 1] < tol) tail.push_back(i);
  return tail;
}

// Per nearby stroke: its nearest point to the end p, the first hit of the ray from p along
// `out`, and the farthest crossing of the stem's tail with it (an overshoot).
std::map<int, Candidate> candidates(const SegmentGrid& grid, const std::vector<SegmentRef>& near,
                                    const std::vector<int>& tail, const Polyline& P,
                                    const std::vector<std::vector<double>>& cum, int k,
                                    bool is_start, Vec2 p, Vec2 out) {
  const double L = cum[k].back();
  std::map<int, Candidate> cand;
  for (SegmentRef s : near) {
    const Vec2 a = grid.a(s), b = grid.b(s);
    Candidate& c = cand[s.stroke];
    const Vec2 q = closest_on_segment(p, a, b);
    if (norm(q - p) < c.dist) {
      c.dist = norm(q - p);
      c.nearest = q;
    }
    const double r = ray_hit(p, out, a, b);
    if (r >= 0 && r < c.ray) {
      c.ray = r;
      c.ray_point = p + r * out;
    }
    for (int i : tail) {
      const Vec2 u = P[i], v = P[i + 1];
      Vec2 x;
      const Contact ct = segment_contact(u, v, a, b, &x);
      if (ct != Contact::Cross && ct != Contact::Touch) continue;
      const double arc = is_start ? cum[k][i] + norm(x - u) : L - cum[k][i] - norm(x - u);
      if (arc > c.over_arc) {
        c.over_arc = arc;
        c.over_point = x;
        c.over_seg = i;
      }
    }
  }
  return cand;
}

Plan classify_one(const Work& w, const SegmentGrid& grid,
                  const std::vector<std::vector<double>>& cum, int k, bool is_start) {
  const double tol = w.tol;
  const Polyline& P = w.strokes[k];
  const Vec2 p = is_start ? P.front() : P.back();
  const Vec2 t = is_start ? start_tangent(P, 2 * tol) : end_tangent(P, 2 * tol);
  const Vec2 out = is_start ? -1.0 * t : t;
  // An end aimed at a stroke meets it across a gap of up to about one pen sample.
  const double reach = pen_reach(tol, w.end_sampling[k][is_start ? 0 : 1]);
  const std::vector<SegmentRef> near =
      segments_near(grid, cum, k, is_start, p, std::max(2 * tol, reach), tol);
  const std::vector<int> tail = tail_segments(P, cum, k, is_start, tol);
  std::map<int, Candidate> cand = candidates(grid, near, tail, P, cum, k, is_start, p, out);

  Plan plan;
  plan.stroke = k;
  plan.is_start = is_start;
  std::vector<int> touched;
  for (auto& [j, c] : cand) {
    const bool aimed = c.ray <= reach;
    if (c.dist > tol && !aimed) continue;
    // Only an end that runs into the stroke is a T: the stroke must lie ahead of it, not
    // beside it (a thin tail, two close parallel strokes).
    const bool ahead = c.dist <= kOnStroke * tol || c.ray <= 2 * tol || aimed || c.over_seg >= 0 ||
                       dot(c.nearest - p, out) >= 0.3 * c.dist;
    if (!ahead) continue;
    touched.push_back(j);
    plan.occluder = j;
    if (c.over_seg >= 0) {
      plan.snap = c.over_point;
      plan.trim_seg = c.over_seg;
    } else {
      plan.snap = c.ray <= tol || c.dist > tol ? c.ray_point : c.nearest;
    }
  }
  if (touched.size() > 1)
    throw Error(std::string("its ") + (is_start ? "start" : "end") + " touches several strokes (" +
                    std::to_string(w.source[touched[0]]) + " and " +
                    std::to_string(w.source[touched[1]]) + ") near " + w.where(p),
                w.source[k], w.input_point(w.source[k], p),
                "a stroke may end on one other stroke only");
  return plan;
}

// Moves the stem's end exactly onto the snap point (trimming an overshoot).
void apply_to_stem(Polyline& P, const Plan& t, double h) {
  if (!t.is_start) {
    if (t.trim_seg >= 0 && t.trim_seg + 1 <= static_cast<int>(P.size())) {
      P.resize(t.trim_seg + 1);
      P.push_back(t.snap);
    } else if (norm(t.snap - P.back()) < 0.3 * h) {
      P.back() = t.snap;
    } else {
      P.push_back(t.snap);
    }
  } else {
    if (t.trim_seg >= 0 && t.trim_seg + 1 < static_cast<int>(P.size())) {
      P.erase(P.begin(), P.begin() + t.trim_seg + 1);
      P.insert(P.begin(), t.snap);
    } else if (norm(t.snap - P.front()) < 0.3 * h) {
      P.front() = t.snap;
    } else {
      P.insert(P.begin(), t.snap);
    }
  }
}

// Classifies both ends of every open stroke against the strokes as drawn.
std::vector<Plan> plan_endpoints(const Work& w) {
  std::vector<Plan> plans;
  const SegmentGrid grid(w.strokes, w.closed, std::max(w.tol, max_segment(w)));
  const auto cum = arc_lengths(w);
  for (int k = 0; k < static_cast<int>(w.strokes.size()); ++k) {
    if (w.closed[k]) continue;
    plans.push_back(classify_one(w, grid, cum, k, true));
    plans.push_back(classify_one(w, grid, cum, k, false));
  }
  return plans;
}

// Moves every T stem's end onto its snap point: ends first, so a start's segment indices stay
// valid.
void snap_stems(Work& w, const std::vector<Plan>& plans) {
  for (const Plan& t : plans)
    if (t.occluder >= 0 && !t.is_start) apply_to_stem(w.strokes[t.stroke], t, w.spacing);
  for (const Plan& t : plans)
    if (t.occluder >= 0 && t.is_start) apply_to_stem(w.strokes[t.stroke], t, w.spacing);
  for (int k = 0; k < static_cast<int>(w.strokes.size()); ++k) {
    remove_duplicates(w.strokes[k], w.closed[k]);
    if (w.strokes[k].size() < 2)
      throw Error("stroke is too short for its T-junction", w.source[k], -1,
                  "draw the stroke longer");
  }
}

// Where a T point goes on its occluder: at parameter t of segment seg.
struct Insert {
  int seg;
  double t;
  int plan;
};

// The nearest point of each T's occluder to its snap point (skipping its own stroke's segments
// near the end), listed per occluder.
std::vector<std::vector<Insert>> locate_on_occluders(const Work& w,
                                                     const std::vector<Plan>& plans) {
  std::vector<std::vector<Insert>> inserts(w.strokes.size());
  const SegmentGrid grid(w.strokes, w.closed, std::max(w.tol, max_segment(w)));
  const auto cum = arc_lengths(w);
  for (int i = 0; i < static_cast<int>(plans.size()); ++i) {
    const Plan& t = plans[i];
    if (t.occluder < 0) continue;
    double best = INFINITY;
    Insert ins{-1, 0, i};
    grid.visit_near(t.snap, w.tol, [&](SegmentRef s) {
      if (s.stroke != t.occluder) return;
      if (s.stroke == t.stroke && !far_on_own(cum[s.stroke], s.index, t.is_start, w.tol)) return;
      double u;
      const double d = norm(closest_on_segment(t.snap, grid.a(s), grid.b(s), &u) - t.snap);
      if (d < best) {
        best = d;
        ins.seg = s.index;
        ins.t = u;
      }
    });
    if (ins.seg < 0)
      throw Error("its T-junction point was lost while snapping", w.source[t.stroke]);
    inserts[t.occluder].push_back(ins);
  }
  return inserts;
}

// Inserts the T points of occluder j into it, each becoming (or replacing a very near) vertex;
// records each plan's occluder vertex in occluder_point.
void insert_t_points(Work& w, int j, std::vector<Insert>& list, const std::vector<Plan>& plans,
                     std::vector<int>& occluder_point) {
  std::sort(list.begin(), list.end(), [](const Insert& a, const Insert& b) {
    return a.seg != b.seg ? a.seg < b.seg : a.t < b.t;
  });
  const Polyline& P = w.strokes[j];
  const int np = static_cast<int>(P.size());
  const bool closed = w.closed[j];
  Polyline out;
  std::vector<int> new_index(np, -1);
  std::size_t next = 0;
  std::vector<std::pair<int, int>> replace_later;  // (old vertex, plan)
  for (int v = 0; v < np; ++v) {
    new_index[v] = static_cast<int>(out.size());
    out.push_back(P[v]);
    for (; next < list.size() && list[next].seg == v; ++next) {
      const Insert& ins = list[next];
      const Vec2 snap = plans[ins.plan].snap;
      const int vb = (v + 1) % np;
      const double len = norm(P[vb] - P[v]);
      const bool a_is_end = !closed && v == 0;
      const bool b_is_end = !closed && vb == np - 1;
      if (ins.t * len < 0.3 * w.spacing && !a_is_end) {
        out[new_index[v]] = snap;
        occluder_point[ins.plan] = new_index[v];
      } else if ((1 - ins.t) * len < 0.3 * w.spacing && !b_is_end) {
        replace_later.push_back({vb, ins.plan});
      } else {
        occluder_point[ins.plan] = static_cast<int>(out.size());
        out.push_back(snap);
      }
    }
  }
  for (auto [v, plan] : replace_later) {
    out[new_index[v]] = plans[plan].snap;
    occluder_point[plan] = new_index[v];
  }
  // Two T's on one occluder vertex would be a triple point.
  std::vector<int> used;
  for (const Insert& ins : list) used.push_back(occluder_point[ins.plan]);
  std::sort(used.begin(), used.end());
  if (std::adjacent_find(used.begin(), used.end()) != used.end())
    throw Error("two strokes end at the same point of this stroke", w.source[j], -1,
                "move one of the T-junctions apart");
  w.strokes[j] = std::move(out);
}

std::vector<Endpoint> endpoint_records(const std::vector<Plan>& plans,
                                       const std::vector<int>& occluder_point) {
  std::vector<Endpoint> endpoints;
  for (int i = 0; i < static_cast<int>(plans.size()); ++i) {
    const Plan& t = plans[i];
    Endpoint e;
    e.stroke = t.stroke;
    e.is_start = t.is_start;
    if (t.occluder >= 0) {
      e.kind = EndpointKind::TJunction;
      e.occluder = t.occluder;
      e.occluder_point = occluder_point[i];
    }
    endpoints.push_back(e);
  }
  return endpoints;
}

}  // namespace

std::vector<Endpoint> classify_endpoints(Work& w) {
  const std::vector<Plan> plans = plan_endpoints(w);
  snap_stems(w, plans);
  // Then the occluders, located after the stems moved. A stem whose occluder is its own stroke:
  // the stem's end point did not move, but keep the occluder's indices (they are final now).
  std::vector<std::vector<Insert>> inserts = locate_on_occluders(w, plans);
  std::vector<int> occluder_point(plans.size(), -1);
  for (int j = 0; j < static_cast<int>(w.strokes.size()); ++j)
    if (!inserts[j].empty()) insert_t_points(w, j, inserts[j], plans, occluder_point);
  return endpoint_records(plans, occluder_point);
}

}  // namespace smoothsketch::sketch_detail
