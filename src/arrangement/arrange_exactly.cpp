// SPDX-License-Identifier: GPL-3.0-or-later
// The exact builder: CGAL's arrangement of every segment, then its pieces merged into edges
// between crossings, cusps and artificial vertices.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "exact_segments.hpp"
#include "smoothsketch/arrangement.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch {

using arrangement_detail::arrange_segments;
using arrangement_detail::ArrHalfedge;
using arrangement_detail::SegmentArrangement;

namespace {

// A curve without zero-length segments, remembering original point indices.
struct CleanCurve {
  std::vector<Vec2> points;
  std::vector<int> original;  // original point index of each point
  std::vector<bool> visible;
  std::vector<int> label;
  std::set<int> cusps;  // indices into points
};

std::vector<CleanCurve> clean_curves(const LabeledDrawing& d) {
  std::vector<CleanCurve> out;
  for (size_t c = 0; c < d.curves.size(); ++c) {
    const LabeledCurve& lc = d.curves[c];
    const int ci = static_cast<int>(c);
    const size_t n = lc.points.size();
    if (lc.visible.size() != n || lc.label.size() != n)
      throw Error("completed curve needs one visible flag and one label per segment", ci);
    CleanCurve cc;
    std::vector<int> remap(n, -1);
    for (size_t i = 0; i < n; ++i) {
      const Vec2 p = lc.points[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw Error("point is not finite", ci, static_cast<int>(i));
      if (!cc.points.empty() && cc.points.back() == p) {  // zero-length segment: drop it
        remap[i] = static_cast<int>(cc.points.size()) - 1;
        continue;
      }
      remap[i] = static_cast<int>(cc.points.size());
      cc.points.push_back(p);
      cc.original.push_back(static_cast<int>(i));
      cc.visible.push_back(lc.visible[i]);
      cc.label.push_back(lc.label[i]);
    }
    while (cc.points.size() > 1 && cc.points.back() == cc.points.front()) {
      for (auto& r : remap)
        if (r == static_cast<int>(cc.points.size()) - 1) r = 0;
      cc.points.pop_back();
      cc.original.pop_back();
      cc.visible.pop_back();
      cc.label.pop_back();
    }
    if (cc.points.size() < 3) throw Error("a closed contour needs at least 3 distinct points", ci);
    for (int k : lc.cusps) {
      if (k < 0 || k >= static_cast<int>(n)) throw Error("cusp index out of range", ci, k);
      cc.cusps.insert(remap[k]);
    }
    for (int k : lc.crossings)
      if (k < 0 || k >= static_cast<int>(n)) throw Error("crossing index out of range", ci, k);
    out.push_back(std::move(cc));
  }
  return out;
}

}  // namespace

PlanarArrangement arrange_exactly(const LabeledDrawing& drawing) {
  if (drawing.curves.empty()) throw Error("the drawing has no contours");
  const std::vector<CleanCurve> curves = clean_curves(drawing);

  // Global points and segments; segment s of curve c is offset[c] + i.
  std::vector<Vec2> points;
  std::vector<std::array<int, 2>> segments;
  std::vector<int> offset;
  std::vector<std::pair<int, int>> seg_origin;  // (curve, clean index)
  for (size_t c = 0; c < curves.size(); ++c) {
    offset.push_back(static_cast<int>(points.size()));
    const int n = static_cast<int>(curves[c].points.size());
    for (int i = 0; i < n; ++i) {
      points.push_back(curves[c].points[i]);
      segments.push_back({offset[c] + i, offset[c] + (i + 1) % n});
      seg_origin.push_back({static_cast<int>(c), i});
    }
  }
  const SegmentArrangement arr = arrange_segments(points, segments);

  // Each curve as a cycle of arrangement half-edges.
  std::vector<std::vector<int>> cycle(curves.size());
  for (size_t c = 0; c < curves.size(); ++c)
    for (size_t i = 0; i < curves[c].points.size(); ++i)
      for (int h : arr.segment_pieces[offset[c] + i]) cycle[c].push_back(h);

  const int nv = static_cast<int>(arr.vertices.size());
  struct Pass {
    int curve, pos;
  };  // the curve arrives at the vertex by cycle[curve][pos]
  std::vector<std::vector<Pass>> passes(nv);
  for (size_t c = 0; c < curves.size(); ++c)
    for (size_t j = 0; j < cycle[c].size(); ++j)
      passes[arr.halfedges[cycle[c][j]].target].push_back(
          {static_cast<int>(c), static_cast<int>(j)});
  std::vector<bool> is_cusp(nv, false);
  std::vector<std::pair<int, int>> origin(nv, {-1, -1});
  for (size_t c = 0; c < curves.size(); ++c) {
    for (size_t i = 0; i < curves[c].points.size(); ++i) {
      const int v = arr.point_vertex[offset[c] + i];
      if (origin[v].first < 0) origin[v] = {static_cast<int>(c), curves[c].original[i]};
    }
    for (int k : curves[c].cusps) is_cusp[arr.point_vertex[offset[c] + k]] = true;
  }
  auto where = [&](int v, const std::string& what, const std::string& hint = {}) {
    const Vec2 p = arr.vertices[v].point;
    return Error(what + " at " + drawing.frame.where(p), origin[v].first, origin[v].second, hint);
  };
  // Planar vertices: crossings, cusps, one artificial vertex per loop with neither.
  PlanarArrangement g;
  g.frame = drawing.frame;
  std::vector<int> planar_of(nv, -1);
  for (int v = 0; v < nv; ++v) {
    const size_t k = passes[v].size();
    if (k > 2)
      throw where(v, std::to_string(k) + " contour strands meet (triple point)",
                  "contours must be generic");
    if (k == 2 && is_cusp[v])
      throw where(v, "a cusp lies on a crossing", "contours must be generic");
    if (k == 2 || is_cusp[v]) {
      planar_of[v] = static_cast<int>(g.vertices.size());
      g.vertices.push_back({arr.vertices[v].point,
                            k == 2 ? PlanarVertex::Kind::Crossing : PlanarVertex::Kind::Cusp});
      g.vertex_origin.push_back(origin[v]);
    }
  }
  for (size_t c = 0; c < curves.size(); ++c) {
    bool has = false;
    for (int h : cycle[c]) has = has || planar_of[arr.halfedges[h].target] >= 0;
    if (!has) {
      const int v = arr.halfedges[cycle[c].back()].target;
      planar_of[v] = static_cast<int>(g.vertices.size());
      g.vertices.push_back({arr.vertices[v].point, PlanarVertex::Kind::Artificial});
      g.vertex_origin.push_back(origin[v]);
    }
  }
  // Label and visibility of each piece. A change at a regular point right next to a computed
  // crossing (the occluder's polyline lacks the crossing point, so the exact intersection falls
  // just beside the occluded curve's point) moves onto that crossing.
  std::vector<std::vector<std::pair<int, bool>>> piece(curves.size());
  for (size_t c = 0; c < curves.size(); ++c) {
    for (int h : cycle[c]) {
      const auto [ci, si] = seg_origin[arr.halfedges[h].segment];
      piece[c].push_back({curves[ci].label[si], curves[ci].visible[si]});
    }
    const auto& cy = cycle[c];
    const int m = static_cast<int>(cy.size());
    auto at = [&](int j) { return ((j % m) + m) % m; };
    for (int j = 0; j < m; ++j) {
      const int v = arr.halfedges[cy[j]].target;
      if (passes[v].size() != 1 || is_cusp[v] || piece[c][j] == piece[c][at(j + 1)]) continue;
      const int seg_before = arr.halfedges[cy[j]].segment,
                seg_after = arr.halfedges[cy[at(j + 1)]].segment;
      int forward = -1, backward = -1;
      for (int t = j + 1; t <= j + m && arr.halfedges[cy[at(t)]].segment == seg_after; ++t)
        if (passes[arr.halfedges[cy[at(t)]].target].size() == 2) {
          forward = t;
          break;
        }
      for (int t = j; t > j - m && arr.halfedges[cy[at(t)]].segment == seg_before; --t)
        if (passes[arr.halfedges[cy[at(t)]].source].size() == 2) {
          backward = t;
          break;
        }
      if (forward < 0 && backward < 0) continue;
      const Vec2 p = arr.vertices[v].point;
      const double df = forward < 0
                            ? INFINITY
                            : norm(arr.vertices[arr.halfedges[cy[at(forward)]].target].point - p);
      const double db = backward < 0
                            ? INFINITY
                            : norm(arr.vertices[arr.halfedges[cy[at(backward)]].source].point - p);
      if (df <= db)
        for (int t = j + 1; t <= forward; ++t) piece[c][at(t)] = piece[c][j];
      else
        for (int t = backward; t <= j; ++t) piece[c][at(t)] = piece[c][at(j + 1)];
    }
  }
  // Planar edges: runs of half-edges between planar vertices.
  std::vector<int> arr_edge(arr.halfedges.size(), -1);  // along half-edge -> planar edge
  for (size_t c = 0; c < curves.size(); ++c) {
    const auto& cy = cycle[c];
    const size_t m = cy.size();
    size_t start = 0;
    while (planar_of[arr.halfedges[cy[start]].source] < 0) ++start;
    PlanarEdge cur;
    for (size_t t = 0; t < m; ++t) {
      const int h = cy[(start + t) % m];
      const ArrHalfedge& ah = arr.halfedges[h];
      const int ci = static_cast<int>(c);
      const auto [label, vis] = piece[c][(start + t) % m];
      if (cur.polyline.empty()) {
        cur.from = planar_of[ah.source];
        cur.polyline.push_back(arr.vertices[ah.source].point);
        cur.label = label;
        cur.visible = vis;
        cur.curve = ci;
        cur.left_face = ah.face;
        cur.right_face = arr.halfedges[ah.twin].face;
      } else if (label != cur.label || vis != cur.visible) {
        throw where(
            ah.source,
            vis != cur.visible
                ? "visibility changes at a point that is neither a cusp nor a crossing"
                : "the label changes at a point that is neither a cusp nor a crossing (R3)");
      }
      arr_edge[h] = static_cast<int>(g.edges.size());
      cur.polyline.push_back(arr.vertices[ah.target].point);
      if (planar_of[ah.target] >= 0) {
        cur.to = planar_of[ah.target];
        g.edges.push_back(std::move(cur));
        cur = PlanarEdge{};
      }
    }
  }
  // Faces and boundary walks.
  g.faces.resize(arr.faces.size());
  auto planar_halfedge = [&](int h) {
    const ArrHalfedge& ah = arr.halfedges[h];
    return ah.along ? 2 * arr_edge[h] : 2 * arr_edge[ah.twin] + 1;
  };
  for (size_t f = 0; f < arr.faces.size(); ++f) {
    PlanarFace& face = g.faces[f];
    face.unbounded = arr.faces[f].unbounded;
    if (face.unbounded) g.unbounded_face = static_cast<int>(f);
    for (int h0 : arr.faces[f].ccbs) {
      std::vector<int> walk;
      int h = h0;
      do {
        if (planar_of[arr.halfedges[h].source] >= 0) walk.push_back(planar_halfedge(h));
        h = arr.halfedges[h].next;
      } while (h != h0);
      face.boundary.push_back(std::move(walk));
    }
    face.euler = 2 - static_cast<int>(face.boundary.size()) - (face.unbounded ? 1 : 0);
  }
  // Outgoing order at planar vertices.
  g.outgoing.resize(g.vertices.size());
  for (int v = 0; v < nv; ++v)
    if (planar_of[v] >= 0)
      for (int h : arr.vertices[v].outgoing) g.outgoing[planar_of[v]].push_back(planar_halfedge(h));
  // Strands through every vertex.
  g.strands.resize(g.vertices.size());
  for (int v = 0; v < nv; ++v) {
    if (planar_of[v] < 0) continue;
    for (const Pass& p : passes[v]) {
      const auto& cy = cycle[p.curve];
      g.strands[planar_of[v]].push_back(
          {arr_edge[cy[p.pos]], arr_edge[cy[(p.pos + 1) % cy.size()]]});
    }
  }

  // Sheet counts (R0): n(left) = n(right) + 2, outside 0.
  if (!assign_sheet_counts(g))
    throw Error(
        "the sheet counts of the regions are inconsistent: the labeling/orientation is "
        "inconsistent");
  return g;
}

}  // namespace smoothsketch
