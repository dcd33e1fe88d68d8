// SPDX-License-Identifier: GPL-3.0-or-later
// Joining strokes that meet end to end as drawn, nesting depths and the outer-contour check.
#include <algorithm>
#include <cmath>

#include "prepare_work.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/tolerances.hpp"

namespace smoothsketch::sketch_detail {
namespace {

struct End {
  int stroke;
  bool is_start;
  Vec2 p;
};

const char* end_name(bool is_start) { return is_start ? "start" : "end"; }

// All pairs of open-stroke endpoints closer than tol (sweep along x).
std::vector<std::pair<End, End>> touching_pairs(const Work& w) {
  std::vector<End> ends;
  for (int k = 0; k < static_cast<int>(w.strokes.size()); ++k) {
    if (w.closed[k]) continue;
    ends.push_back({k, true, w.strokes[k].front()});
    ends.push_back({k, false, w.strokes[k].back()});
  }
  std::sort(ends.begin(), ends.end(), [](const End& u, const End& v) { return u.p.x < v.p.x; });
  std::vector<std::pair<End, End>> pairs;
  for (std::size_t i = 0; i < ends.size(); ++i)
    for (std::size_t j = i + 1; j < ends.size() && ends[j].p.x - ends[i].p.x <= w.tol; ++j) {
      const End& u = ends[i];
      const End& v = ends[j];
      if (u.stroke == v.stroke && length(w.strokes[u.stroke], false) <= 3 * w.tol)
        continue;  // a tiny stroke
      if (norm(u.p - v.p) <= w.tol) pairs.push_back({u, v});
    }
  return pairs;
}

}  // namespace

void merge_touching_endpoints(Work& w) {
  const int n = static_cast<int>(w.strokes.size());
  std::vector<int> next(n, -1), prev(n, -1);  // next[i] = j: i's end joins j's start
  for (auto [a, b] : touching_pairs(w)) {
    if (a.is_start == b.is_start)
      throw Error(std::string("its ") + end_name(a.is_start) + " touches the " +
                      end_name(b.is_start) + " of stroke " + std::to_string(w.source[b.stroke]) +
                      ", and their directions disagree",
                  w.source[a.stroke], w.input_point(w.source[a.stroke], a.p),
                  "strokes that meet end to end must continue each other in the same direction "
                  "(reverse one), or one must end on the other in a T-junction");
    if (a.is_start) std::swap(a, b);  // a: an end, b: a start
    const Vec2 ta = end_tangent(w.strokes[a.stroke], 2 * w.tol);
    const Vec2 tb = start_tangent(w.strokes[b.stroke], 2 * w.tol);
    // A stroke returning to its own start closes even at a corner (a drawn polygon); two
    // different strokes must continue each other smoothly.
    const double min_dot = a.stroke == b.stroke ? -0.5 : 0.5;
    if (dot(ta, tb) < min_dot)
      throw Error("its end touches the start of stroke " + std::to_string(w.source[b.stroke]) +
                      " at a corner near " + w.where(a.p) +
                      " (neither a smooth join nor a T-junction)",
                  w.source[a.stroke], w.input_point(w.source[a.stroke], a.p),
                  "strokes meeting end to end must continue each other smoothly; otherwise end one "
                  "stroke on the other, or leave a gap");
    if (next[a.stroke] >= 0 || prev[b.stroke] >= 0) {
      const int other = next[a.stroke] >= 0 ? next[a.stroke] : prev[b.stroke];
      throw Error("its end touches the ends of several strokes (" +
                      std::to_string(w.source[b.stroke]) + " and " +
                      std::to_string(w.source[other]) + ")",
                  w.source[a.stroke], -1, "at most two stroke ends may meet at one point");
    }
    next[a.stroke] = b.stroke;
    prev[b.stroke] = a.stroke;
  }
  // Join each chain into its first stroke; a chain that comes back to its start closes.
  std::vector<bool> used(n, false);
  std::vector<Polyline> strokes;
  std::vector<bool> closed;
  std::vector<int> source;
  std::vector<std::vector<PreparedSketch::Piece>> pieces;
  auto emit_chain = [&](int first) {
    Polyline p;
    std::vector<PreparedSketch::Piece> made;
    bool is_closed = false;
    for (int k = first; k >= 0 && !used[k]; k = next[k]) {
      used[k] = true;
      made.insert(made.end(), w.pieces[k].begin(), w.pieces[k].end());
      for (const Vec2& q : w.strokes[k])
        if (p.empty() || !(q == p.back())) p.push_back(q);
      if (next[k] == first) is_closed = true;
    }
    if (!is_closed && w.closed[first]) is_closed = true;
    if (is_closed && !w.closed[first]) {
      while (p.size() > 2 && p.back() == p.front()) p.pop_back();
      if (p.size() < 3 || unsigned_area(p) < kMinClosedArea)
        throw Error("closed stroke has zero area", w.source[first]);
    }
    strokes.push_back(std::move(p));
    closed.push_back(is_closed);
    source.push_back(w.source[first]);
    pieces.push_back(std::move(made));
  };
  // In input order of each chain's first-listed stroke; a cycle starts at its lowest index.
  for (int k = 0; k < n; ++k) {
    if (used[k]) continue;
    int head = k;
    while (prev[head] >= 0 && prev[head] != k) head = prev[head];
    emit_chain(prev[head] == k && head != k ? k : head);
  }
  w.strokes = std::move(strokes);
  w.closed = std::move(closed);
  w.source = std::move(source);
  w.pieces = std::move(pieces);
}

std::vector<int> nesting_depths(const std::vector<Polyline>& strokes,
                                const std::vector<bool>& closed) {
  const int n = static_cast<int>(strokes.size());
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> box(n);
  Box all{INFINITY, INFINITY, -INFINITY, -INFINITY};
  int nclosed = 0;
  for (int k = 0; k < n; ++k) {
    Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (Vec2 p : strokes[k])
      b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
    box[k] = b;
    if (!closed[k] || strokes[k].empty()) continue;
    ++nclosed;
    all = {std::min(all.x0, b.x0), std::min(all.y0, b.y0), std::max(all.x1, b.x1),
           std::max(all.y1, b.y1)};
  }
  std::vector<int> depth(n, -1);
  if (nclosed == 0) return depth;
  // A uniform grid of bounding boxes, so each containment query only meets nearby strokes.
  const int g = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(nclosed))), 1, 256);
  const double wx = std::max(all.x1 - all.x0, kNonZero), wy = std::max(all.y1 - all.y0, kNonZero);
  auto cell = [&](double v, double lo, double w) {
    const double c =
        (v - lo) / w * g;  // not finite for overflowing input: checked later, never cast
    return std::isfinite(c)
               ? std::clamp(static_cast<int>(std::clamp(c, 0.0, double(g - 1))), 0, g - 1)
               : 0;
  };
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(g) * g);
  for (int k = 0; k < n; ++k) {
    if (!closed[k] || strokes[k].empty()) continue;
    const Box& b = box[k];
    for (int ix = cell(b.x0, all.x0, wx); ix <= cell(b.x1, all.x0, wx); ++ix)
      for (int iy = cell(b.y0, all.y0, wy); iy <= cell(b.y1, all.y0, wy); ++iy)
        grid[ix * g + iy].push_back(k);
  }
  for (int i = 0; i < n; ++i) {
    if (!closed[i] || strokes[i].empty()) continue;
    depth[i] = 0;
    const Vec2 q = strokes[i][0];
    for (int j : grid[cell(q.x, all.x0, wx) * g + cell(q.y, all.y0, wy)]) {
      if (j == i) continue;
      const Box& b = box[j];
      if (q.x < b.x0 || q.x > b.x1 || q.y < b.y0 || q.y > b.y1) continue;
      if (inside(strokes[j], q)) ++depth[i];
    }
  }
  return depth;
}

void check_outer_orientation(const Work& w) {
  const std::vector<int> depth = nesting_depths(w.strokes, w.closed);
  for (std::size_t k = 0; k < w.strokes.size(); ++k)
    if (depth[k] == 0 && signed_area(w.strokes[k]) < 0)
      throw Error("the outermost contour runs clockwise; outer contours must run counter-clockwise",
                  w.source[k], -1,
                  "the surface lies on the left of each stroke: reverse the stroke, or leave "
                  "PrepareOptions::orient at its default (infer)");
}

}  // namespace smoothsketch::sketch_detail
