// SPDX-License-Identifier: GPL-3.0-or-later
#include "segment_crossings.hpp"
#include "bounds.hpp"
#include "not_generic.hpp"

#include <algorithm>
#include <cmath>

#include "smoothsketch/error.hpp"
#include "smoothsketch/tolerances.hpp"

namespace smoothsketch::arrangement_detail {

namespace {

// The grid's least extent, so a drawing whose points coincide still gets cells of non-zero size.
constexpr double kMinExtent = 1e-9;
// The cells' relative widening, so the box's far edge falls inside the last cell.
constexpr double kCellSlack = 1e-9;
// The squared sine of the angle between two segments below which they count as parallel.
constexpr double kParallelSine2 = 1e-28;
// The sine of the angle at p between q and the segment p->p2 below which q is on its line.
constexpr double kCollinearSine = 1e-12;
// How far outside [0, 1] a crossing's segment parameter may round and still be a crossing.
constexpr double kParameterSlack = 1e-12;
// A crossing this close (in segment parameter) to a segment's end touches the other contour
// at a vertex: not a transverse crossing.
constexpr double kInteriorMargin = 1e-9;

struct SegRef {
  int curve, seg;
};

}  // namespace

std::vector<SegmentCrossing> find_crossings(const std::vector<std::vector<Vec2>>& curves,
                                            const Frame& frame, double min_sine) {
  std::vector<SegRef> segs;
  core_detail::Bounds2 box;
  for (int c = 0; c < static_cast<int>(curves.size()); ++c)
    for (int i = 0; i < static_cast<int>(curves[c].size()); ++i) {
      segs.push_back({c, i});
      box.add(curves[c][i]);
    }
  const double x0 = box.x0, y0 = box.y0, x1 = box.x1, y1 = box.y1;
  std::vector<SegmentCrossing> out;
  if (segs.empty()) return out;
  const double extent = std::max({x1 - x0, y1 - y0, kMinExtent});
  const int dim =
      std::clamp(static_cast<int>(std::sqrt(static_cast<double>(segs.size()))), 1, 1024);
  const double h = extent / dim * (1 + kCellSlack);
  auto cell_of = [&](double v, double o) {
    return std::clamp(static_cast<int>((v - o) / h), 0, dim - 1);
  };
  std::vector<std::vector<int>> cells(static_cast<size_t>(dim) * dim);
  auto seg_pts = [&](int s) {
    const auto& P = curves[segs[s].curve];
    return std::pair<Vec2, Vec2>{P[segs[s].seg], P[(segs[s].seg + 1) % P.size()]};
  };
  for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
    auto [a, b] = seg_pts(s);
    const int cx0 = cell_of(std::min(a.x, b.x), x0), cx1 = cell_of(std::max(a.x, b.x), x0);
    const int cy0 = cell_of(std::min(a.y, b.y), y0), cy1 = cell_of(std::max(a.y, b.y), y0);
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) cells[static_cast<size_t>(cy) * dim + cx].push_back(s);
  }
  for (int cy = 0; cy < dim; ++cy)
    for (int cx = 0; cx < dim; ++cx) {
      const auto& list = cells[static_cast<size_t>(cy) * dim + cx];
      for (size_t u = 0; u < list.size(); ++u)
        for (size_t v = u + 1; v < list.size(); ++v) {
          const int i = std::min(list[u], list[v]), j = std::max(list[u], list[v]);
          auto [p, p2] = seg_pts(i);
          auto [q, q2] = seg_pts(j);
          if (p == q || p == q2 || p2 == q || p2 == q2) continue;  // share a vertex
          const Vec2 r = p2 - p, s = q2 - q;
          const double den = cross(r, s);
          if (den * den <= kParallelSine2 * dot(r, r) * dot(s, s)) {
            // parallel: only an overlap matters, and it is not generic
            if (std::abs(cross(q - p, r)) <= kCollinearSine * norm(r) * (norm(q - p) + kNonZero)) {
              const double rr = dot(r, r);
              const double a = dot(q - p, r) / rr, b = dot(q2 - p, r) / rr;
              if (std::max(a, b) > 0 && std::min(a, b) < 1)
                throw not_generic("two contours overlap", frame, p);
            }
            continue;
          }
          const double t = cross(q - p, s) / den, w = cross(q - p, r) / den;
          if (t < -kParameterSlack || t > 1 + kParameterSlack || w < -kParameterSlack ||
              w > 1 + kParameterSlack)
            continue;
          const Vec2 x = p + t * r;
          if (cell_of(x.x, x0) != cx || cell_of(x.y, y0) != cy)
            continue;  // counted in its own cell
          if (t < kInteriorMargin || t > 1 - kInteriorMargin || w < kInteriorMargin ||
              w > 1 - kInteriorMargin)
            throw not_generic("a contour touches another one without crossing it", frame, x);
          if (den * den < min_sine * min_sine * dot(r, r) * dot(s, s))
            throw not_generic("two contours cross at a grazing angle", frame, x);
          out.push_back({segs[i].curve, segs[i].seg, segs[j].curve, segs[j].seg, t, w, x});
        }
    }
  return out;
}

}  // namespace smoothsketch::arrangement_detail
