// SPDX-License-Identifier: GPL-3.0-or-later
// label_drawing: arrangement -> Huffman labels -> the topology they imply.
#include "smoothsketch/labeling.hpp"
#include "bounds.hpp"
#include "polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "huffman.hpp"
#include "smoothsketch/arrangement.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch {

namespace {

// A face's fallback sample lies this fraction of its first segment's length to the segment's
// left: inside the face, clear of every other edge.
constexpr double kSideStep = 1e-4;
// A segment whose direction's squared cosine with the height direction is below this counts as
// perpendicular to it (whether it holds a critical point is then a rounding error): re-pick.
constexpr double kPerpendicularCos2 = 1e-24;

int find(std::vector<int>& p, int x) { return p[x] == x ? x : p[x] = find(p, p[x]); }

// A point well inside a face: the best of a grid of candidates inside the outer walk and
// outside the holes, by distance to the face boundary.
Vec2 face_sample(const PlanarArrangement& A, const PlanarFace& f) {
  std::vector<std::vector<Vec2>> polys;
  for (const auto& walk : f.boundary) polys.push_back(walk_polygon(A, walk));
  const auto& outer = polys[0];
  const core_detail::Bounds2 box = core_detail::bounds(outer);
  const double x0 = box.x0, y0 = box.y0, x1 = box.x1, y1 = box.y1;
  // Fallback: just left of the outer walk's first segment.
  Vec2 best = 0.5 * (outer[0] + outer[1]) + kSideStep * left_normal(outer[1] - outer[0]);
  double best_d = -1;
  const int g = 14;
  for (int iy = 0; iy < g; ++iy)
    for (int ix = 0; ix < g; ++ix) {
      const Vec2 p{x0 + (x1 - x0) * (ix + 0.5) / g, y0 + (y1 - y0) * (iy + 0.5) / g};
      if (!core_detail::point_in_polygon(outer, p)) continue;
      bool in_hole = false;
      for (size_t k = 1; k < polys.size() && !in_hole; ++k)
        in_hole = core_detail::point_in_polygon(polys[k], p);
      if (in_hole) continue;
      double d = 1e300;
      for (const auto& poly : polys)
        for (size_t i = 0; i < poly.size() && d > best_d; ++i)
          d = std::min(d, point_segment_distance2(p, poly[i], poly[(i + 1) % poly.size()]));
      if (d > best_d) {
        best_d = d;
        best = p;
      }
    }
  return best;
}

}  // namespace

int sheets_at(const LabeledDrawing& drawing, Vec2 p) {
  int w = 0;
  for (const auto& c : drawing.curves) w += core_detail::winding_number(c.points, p);
  return 2 * w;
}

int morse_euler_characteristic(const LabeledDrawing& drawing) {
  // An irrational direction; re-pick if some segment is (nearly) perpendicular to it.
  for (double a = 0.6180339887498949;; a += 0.1234567) {
    const Vec2 g{std::cos(a), std::sin(a)};
    bool degenerate = false;
    int chi = 0;
    for (const auto& c : drawing.curves) {
      const int n = static_cast<int>(c.points.size());
      std::vector<bool> cusp(n, false);
      for (int k : c.cusps) cusp[k] = true;
      for (int i = 0; i < n && !degenerate; ++i) {
        const Vec2 tin = c.points[i] - c.points[(i + n - 1) % n];
        const Vec2 tout = c.points[(i + 1) % n] - c.points[i];
        const double a1 = dot(tin, g), a2 = dot(tout, g);
        if (a1 * a1 < kPerpendicularCos2 * dot(tin, tin) ||
            a2 * a2 < kPerpendicularCos2 * dot(tout, tout))
          degenerate = true;
        if (cusp[i]) {
          // A polyline cusp opens by a small angle: its tangent LINE turns from tin to -tout
          // there, and a direction g perpendicular to a line inside that gap is counted here.
          const Vec2 line_out = -1.0 * tout;
          if (a1 * dot(line_out, g) < 0) chi += cross(tin, line_out) > 0 ? 1 : -1;
          continue;
        }
        if (a1 * a2 < 0) chi += cross(tin, tout) > 0 ? 1 : -1;
      }
    }
    if (!degenerate) return chi;
  }
}

LabelingResult label_drawing(const LabeledDrawing& unlabeled, const LabelingOptions& options) {
  const ArrangedDrawing arranged = arrange_inserting_crossings(
      unlabeled, std::sin(options.min_crossing_degrees * 3.14159265358979 / 180));
  const PlanarArrangement& A = arranged.arrangement;
  options.deadline.check("labeling: arrangement");
  LabelingResult res;
  res.drawing = arranged.drawing;
  for (const auto& f : A.faces) {
    LabelingFace lf;
    lf.sheets = f.sheets;
    lf.boundary_walks = static_cast<int>(f.boundary.size());
    lf.unbounded = f.unbounded;
    if (options.face_samples && !f.unbounded && !f.boundary.empty()) {
      options.deadline.poll("labeling: face samples", 64);
      lf.sample = face_sample(A, f);
    }
    res.faces.push_back(lf);
  }
  res.morse_euler_characteristic = morse_euler_characteristic(arranged.drawing);
  const auto h = labeling::solve_labels(A, static_cast<int>(arranged.drawing.curves.size()),
                                        options.max_search_steps, options.deadline);
  if (!h.ok) {
    res.reason = h.reason;
    res.where = h.where;
    return res;
  }
  res.consistent = true;
  for (size_t r = 0; r < A.edges.size(); ++r) {
    auto& curve = res.drawing.curves[A.edges[r].curve];
    const int n = static_cast<int>(curve.points.size());
    const int first = arranged.edge_first_point[r];
    for (size_t k = 0; k + 1 < A.edges[r].polyline.size(); ++k)
      curve.label[(first + k) % n] = h.run_label[r];
  }
  // Topology: chi = V - E + F of the coarse panel complex (docs/design.md 6.4) and components by
  // union-find over panels (face, sheet) along the gluings of 6.2.
  const auto sheets = [&](int f) { return A.faces[f].sheets; };
  long V = 0, E = 0, F = 0;
  for (size_t v = 0; v < A.vertices.size(); ++v) {
    int lo = 1 << 30;
    for (const auto& [in, out] : A.strands[v])
      for (int r : {in, out})
        lo = std::min({lo, sheets(A.edges[r].left_face), sheets(A.edges[r].right_face)});
    if (A.vertices[v].kind == PlanarVertex::Kind::Crossing)
      V += lo + 2;
    else if (A.vertices[v].kind == PlanarVertex::Kind::Cusp)
      V += lo;
    else
      V += sheets(A.edges[A.strands[v][0].second].right_face) + 1;
  }
  for (const auto& run : A.edges) E += sheets(run.right_face) + 1;
  std::vector<int> panel_base(A.faces.size() + 1, 0);
  for (size_t f = 0; f < A.faces.size(); ++f) {
    if (!A.faces[f].unbounded)
      F += static_cast<long>(sheets(static_cast<int>(f))) *
           (2 - static_cast<int>(A.faces[f].boundary.size()));
    panel_base[f + 1] =
        panel_base[f] + std::max(0, A.faces[f].unbounded ? 0 : sheets(static_cast<int>(f)));
  }
  res.euler_characteristic = static_cast<int>(V - E + F);
  std::vector<int> parent(panel_base.back());
  std::iota(parent.begin(), parent.end(), 0);
  auto join = [&](int f1, int i1, int f2, int i2) {
    parent[find(parent, panel_base[f1] + i1)] = find(parent, panel_base[f2] + i2);
  };
  for (size_t r = 0; r < A.edges.size(); ++r) {
    const auto& run = A.edges[r];
    const int d = h.run_label[r], B = run.left_face, Af = run.right_face, n = sheets(Af);
    join(B, d, B, d + 1);
    for (int i = 0; i < d; ++i) join(B, i, Af, i);
    for (int i = d + 2; i <= n + 1; ++i) join(B, i, Af, i - 2);
  }
  int comps = 0;
  for (int p = 0; p < static_cast<int>(parent.size()); ++p) comps += find(parent, p) == p;
  res.components = comps;
  res.genus = (2 * comps - res.euler_characteristic) / 2;
  return res;
}

}  // namespace smoothsketch
