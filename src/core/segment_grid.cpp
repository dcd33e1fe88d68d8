// SPDX-License-Identifier: GPL-3.0-or-later
#include "segment_grid.hpp"

#include <algorithm>
#include <cmath>

namespace smoothsketch::core_detail {

SegmentGrid::SegmentGrid(const std::vector<Polyline>& strokes, const std::vector<bool>& closed,
                         double cell)
    : strokes_(&strokes), cell_(cell) {
  for (int k = 0; k < static_cast<int>(strokes.size()); ++k) {
    const int n = static_cast<int>(strokes[k].size());
    const int m = closed[k] ? n : n - 1;
    for (int i = 0; i < m; ++i) {
      const SegmentRef s{k, i};
      const Vec2 p = a(s), q = b(s);
      const auto x0 = cell_of(std::min(p.x, q.x)), x1 = cell_of(std::max(p.x, q.x));
      const auto y0 = cell_of(std::min(p.y, q.y)), y1 = cell_of(std::max(p.y, q.y));
      for (auto ix = x0; ix <= x1; ++ix)
        for (auto iy = y0; iy <= y1; ++iy) entries_.push_back({key(ix, iy), s});
    }
  }
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& u, const Entry& v) { return u.key < v.key; });
}

std::int64_t SegmentGrid::cell_of(double v) const {
  return static_cast<std::int64_t>(std::floor(v / cell_));
}

void SegmentGrid::visit_near(Vec2 p, double r, const std::function<void(SegmentRef)>& f) const {
  const auto x0 = cell_of(p.x - r), x1 = cell_of(p.x + r), y0 = cell_of(p.y - r),
             y1 = cell_of(p.y + r);
  for (auto ix = x0; ix <= x1; ++ix)
    for (auto iy = y0; iy <= y1; ++iy) {
      const auto k = key(ix, iy);
      auto it = std::lower_bound(entries_.begin(), entries_.end(), k,
                                 [](const Entry& e, std::int64_t kk) { return e.key < kk; });
      for (; it != entries_.end() && it->key == k; ++it) f(it->seg);
    }
}

void SegmentGrid::visit_pairs(const std::function<void(SegmentRef, SegmentRef)>& f) const {
  // A pair sharing several cells is reported only from the first shared cell: the
  // candidates' lowest common key.
  auto lowest_common = [&](SegmentRef s, SegmentRef t) {
    auto cells = [&](SegmentRef u, std::int64_t* out) {
      const Vec2 p = a(u), q = b(u);
      int n = 0;
      for (auto ix = cell_of(std::min(p.x, q.x)); ix <= cell_of(std::max(p.x, q.x)); ++ix)
        for (auto iy = cell_of(std::min(p.y, q.y)); iy <= cell_of(std::max(p.y, q.y)) && n < 64;
             ++iy)
          out[n++] = key(ix, iy);
      return n;
    };
    std::int64_t cs[64], ct[64];
    const int ns = cells(s, cs), nt = cells(t, ct);
    std::int64_t best = INT64_MAX;
    for (int i = 0; i < ns; ++i)
      for (int j = 0; j < nt; ++j)
        if (cs[i] == ct[j]) best = std::min(best, cs[i]);
    return best;
  };
  for (std::size_t i = 0; i < entries_.size();) {
    std::size_t j = i;
    while (j < entries_.size() && entries_[j].key == entries_[i].key) ++j;
    for (std::size_t u = i; u < j; ++u)
      for (std::size_t v = u + 1; v < j; ++v) {
        const SegmentRef s = entries_[u].seg, t = entries_[v].seg;
        if (lowest_common(s, t) == entries_[i].key) f(s, t);
      }
    i = j;
  }
}

Vec2 closest_on_segment(Vec2 p, Vec2 a, Vec2 b, double* tout) {
  const Vec2 d = b - a;
  const double l2 = dot(d, d);
  const double t = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  if (tout) *tout = t;
  return a + t * d;
}

namespace {
double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }
int sgn(double v) { return (v > 0) - (v < 0); }
// c on segment [a,b], given collinear.
bool on_segment(Vec2 a, Vec2 b, Vec2 c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}
}  // namespace

Contact segment_contact(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, Vec2* point) {
  const int d1 = sgn(orient(a0, a1, b0)), d2 = sgn(orient(a0, a1, b1));
  const int d3 = sgn(orient(b0, b1, a0)), d4 = sgn(orient(b0, b1, a1));
  if (d1 == 0 && d2 == 0) {
    // Collinear: overlap when they share more than one point.
    const Vec2 d = a1 - a0;
    double s0 = dot(b0 - a0, d), s1 = dot(b1 - a0, d);
    if (s0 > s1) std::swap(s0, s1);
    const double lo = std::max(0.0, s0), hi = std::min(dot(d, d), s1);
    if (hi < lo) return Contact::None;
    const double l2 = dot(d, d);
    if (point) *point = a0 + (l2 > 0 ? 0.5 * (lo + hi) / l2 : 0.0) * d;
    return hi > lo ? Contact::Overlap : Contact::Touch;
  }
  if (d1 * d2 < 0 && d3 * d4 < 0) {
    if (point) {
      const double t = orient(b0, b1, a0) / (orient(b0, b1, a0) - orient(b0, b1, a1));
      *point = a0 + t * (a1 - a0);
    }
    return Contact::Cross;
  }
  // An end of one segment on the other: b's ends on a first, then a's on b.
  struct EndOn {
    int side;  // the end's orientation against the other segment
    Vec2 end, from, to;
  };
  for (const EndOn& e :
       {EndOn{d1, b0, a0, a1}, EndOn{d2, b1, a0, a1}, EndOn{d3, a0, b0, b1}, EndOn{d4, a1, b0, b1}})
    if (e.side == 0 && on_segment(e.from, e.to, e.end)) {
      if (point) *point = e.end;
      return Contact::Touch;
    }
  return Contact::None;
}

double ray_hit(Vec2 p, Vec2 d, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double den = cross(d, e);
  if (den == 0) return -1;
  const Vec2 w = a - p;
  const double s = cross(w, e) / den;  // along the ray
  const double u = cross(w, d) / den;  // along the segment
  if (s < 0 || u < 0 || u > 1) return -1;
  return s;
}

}  // namespace smoothsketch::core_detail
