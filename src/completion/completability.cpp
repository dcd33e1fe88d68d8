// SPDX-License-Identifier: GPL-3.0-or-later
#include "completability.hpp"
#include "bounds.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "smoothsketch/labeled_drawing.hpp"
#include "smoothsketch/labeling.hpp"

namespace smoothsketch::completion {

OuterRegion::OuterRegion(const PreparedSketch& s) {
  core_detail::Bounds2 box;
  for (const auto& st : s.strokes)
    for (Vec2 p : st.points) box.add(p);
  const double x0 = box.x0, y0 = box.y0, x1 = box.x1, y1 = box.y1;
  // A positive extent for strokes that are a point, so the grid step stays positive.
  constexpr double kSmallestExtent = 1e-6;
  const double ext = std::max({x1 - x0, y1 - y0, kSmallestExtent});
  h_ = ext / 500;
  ox_ = x0 - 8 * h_;
  oy_ = y0 - 8 * h_;
  nx_ = static_cast<int>((x1 - ox_) / h_) + 9;
  ny_ = static_cast<int>((y1 - oy_) / h_) + 9;
  wall_.assign(static_cast<size_t>(nx_) * ny_, 0);
  for (const auto& st : s.strokes) {
    const size_t n = st.points.size();
    if (n < 2) continue;
    const size_t m = st.closed ? n : n - 1;
    for (size_t i = 0; i < m; ++i) {
      const Vec2 a = st.points[i], b = st.points[(i + 1) % n];
      const int steps = static_cast<int>(std::ceil(norm(b - a) / (0.25 * h_))) + 1;
      for (int k = 0; k <= steps; ++k) {
        const Vec2 p = a + (static_cast<double>(k) / steps) * (b - a);
        wall_[index(cell_x(p.x), cell_y(p.y))] = 1;
      }
    }
  }
  outer_.assign(wall_.size(), 0);
  std::deque<int> q{0};
  outer_[0] = 1;
  while (!q.empty()) {
    const int c = q.front();
    q.pop_front();
    const int cx = c % nx_, cy = c / nx_;
    const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (auto& d : nb) {
      const int x = cx + d[0], y = cy + d[1];
      if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
      const int k = index(x, y);
      if (!outer_[k] && !wall_[k]) {
        outer_[k] = 1;
        q.push_back(k);
      }
    }
  }
}

bool OuterRegion::outer(Vec2 p) const {
  const int x = static_cast<int>(std::floor((p.x - ox_) / h_)),
            y = static_cast<int>(std::floor((p.y - oy_) / h_));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return true;
  return outer_[index(x, y)] != 0;
}

namespace {
// The point `off` beyond a cusp's tip, along its tangent.
Vec2 beyond_tip(const Endpoint& e, double off) {
  return e.position + (e.is_start ? -off : off) * normalized(e.tangent);
}

// A cusp is in the outer region when the point just beyond its tip is: an open stroke with both
// ends such cusps and no T on it has no closed surface (figure 3).
std::optional<Explanation> lone_open_stroke(const PreparedSketch& sketch, const OuterRegion& R,
                                            double off) {
  std::vector<int> outer_cusps(sketch.strokes.size(), 0);
  std::vector<bool> has_t(sketch.strokes.size(), false);
  for (const Endpoint& e : sketch.endpoints)
    if (e.kind == EndpointKind::TJunction) {
      has_t[e.stroke] = true;
      has_t[e.occluder] = true;
    }
  for (const Endpoint& e : sketch.endpoints) {
    if (e.kind != EndpointKind::Cusp) continue;
    if (R.outer(beyond_tip(e, off))) ++outer_cusps[e.stroke];
  }
  for (size_t k = 0; k < sketch.strokes.size(); ++k)
    if (!sketch.strokes[k].closed && outer_cusps[k] == 2 && !has_t[k])
      return Explanation{
          "is a lone open stroke: both its ends are cusps in the outer region, and no closed "
          "surface has a single open contour (paper figure 3)",
          static_cast<int>(k), sketch.strokes[k].points[sketch.strokes[k].points.size() / 2]};
  return std::nullopt;
}

std::optional<Explanation> outer_cusp(const PreparedSketch& sketch, const OuterRegion& R,
                                      double off) {
  for (const Endpoint& e : sketch.endpoints) {
    if (e.kind != EndpointKind::Cusp) continue;
    if (R.outer(beyond_tip(e, off)))
      return Explanation{
          std::string("ends in a cusp in the outer region (at its ") +
              (e.is_start ? "start" : "end") +
              "): the cusp's hidden branch would have to lie outside the drawing (paper figure 3a)",
          e.stroke, e.position};
  }
  return std::nullopt;
}

std::optional<Explanation> clockwise_outer_contour(const PreparedSketch& sketch,
                                                   const OuterRegion& R, double off) {
  for (size_t k = 0; k < sketch.strokes.size(); ++k) {
    const auto& P = sketch.strokes[k].points;
    const size_t n = P.size();
    const size_t m = sketch.strokes[k].closed ? n : n - 1;
    int left_outer = 0, right_outer = 0;
    Vec2 where;
    for (size_t i = 0; i < m; ++i) {
      const Vec2 a = P[i], b = P[(i + 1) % n];
      const Vec2 mid = 0.5 * (a + b), nl = left_normal(normalized(b - a));
      if (R.outer(mid + off * nl)) {
        ++left_outer;
        where = mid;
      }
      if (R.outer(mid - off * nl)) ++right_outer;
    }
    // Robust to a few grid artefacts near T-points: most of the outer side must be on the left.
    if (left_outer > 2 && left_outer > right_outer / 4)
      return Explanation{
          "runs clockwise on the outside of the drawing: an outermost contour must run "
          "counter-clockwise, with the surface on its left (paper figure 3b)",
          static_cast<int>(k), where};
  }
  return std::nullopt;
}

// A cusp inside a hole: a bounded region the closed contours enclose but give no surface (a
// torus's hole). Its hidden branch would have nothing in front of it. Such a drawing has
// neither figure-3a nor figure-3b's problem and still no surface, like figure 3c.
std::optional<Explanation> cusp_in_hole(const PreparedSketch& sketch, const OuterRegion& R,
                                        double off) {
  std::vector<std::vector<Vec2>> closed;
  for (const auto& st : sketch.strokes)
    if (st.closed) closed.push_back(st.points);
  const LabeledDrawing contours = closed_strokes_as_labeled_drawing(closed);
  for (const Endpoint& e : sketch.endpoints) {
    if (e.kind != EndpointKind::Cusp) continue;
    const Vec2 beyond = beyond_tip(e, off);
    if (R.outer(beyond) || sheets_at(contours, beyond) != 0) continue;
    bool enclosed = false;
    for (const LabeledCurve& c : contours.curves)
      enclosed = enclosed || sheets_at(LabeledDrawing{{c}, {}}, beyond) != 0;
    if (enclosed)
      return Explanation{
          std::string("ends in a cusp inside a hole of the drawing (at its ") +
              (e.is_start ? "start" : "end") +
              "): the closed contours around it leave no surface there for the cusp's hidden "
              "branch "
              "to lie behind (paper figure 3c: no cusp in the outer region, no clockwise outer "
              "contour, and still no surface)",
          e.stroke, e.position};
  }
  return std::nullopt;
}
}  // namespace

std::optional<Explanation> explain_outer_region(const PreparedSketch& sketch,
                                                const OuterRegion* region) {
  if (sketch.strokes.empty()) return std::nullopt;
  std::optional<OuterRegion> built;
  if (!region) region = &built.emplace(sketch);
  const OuterRegion& R = *region;
  const double off = 4 * R.cell();
  for (auto check : {lone_open_stroke, outer_cusp, clockwise_outer_contour, cusp_in_hole})
    if (std::optional<Explanation> x = check(sketch, R, off)) return x;
  return std::nullopt;
}

}  // namespace smoothsketch::completion
