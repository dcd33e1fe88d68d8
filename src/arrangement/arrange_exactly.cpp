// SPDX-License-Identifier: GPL-3.0-or-later
// The exact builder: CGAL's arrangement of every segment, then its pieces merged into edges
// between crossings, cusps and artificial vertices.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "exact_segments.hpp"
#include "not_generic.hpp"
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

// The curves' segments in one list: segment s of curve c is offset[c] + i, from point
// offset[c] + i to the next point of its closed curve.
struct FlatSegments {
  std::vector<Vec2> points;
  std::vector<std::array<int, 2>> segments;
  std::vector<int> offset;
  std::vector<std::pair<int, int>> origin;  // (curve, clean index)
};

FlatSegments flatten(const std::vector<CleanCurve>& curves) {
  FlatSegments fs;
  for (size_t c = 0; c < curves.size(); ++c) {
    fs.offset.push_back(static_cast<int>(fs.points.size()));
    const int n = static_cast<int>(curves[c].points.size());
    for (int i = 0; i < n; ++i) {
      fs.points.push_back(curves[c].points[i]);
      fs.segments.push_back({fs.offset[c] + i, fs.offset[c] + (i + 1) % n});
      fs.origin.push_back({static_cast<int>(c), i});
    }
  }
  return fs;
}

// The curve arrives at an arrangement vertex by cycle[curve][pos].
struct Pass {
  int curve, pos;
};

// The curves traced through the exact arrangement of their segments: each curve as a cycle of
// arrangement half-edges, the strands through each vertex, its cusps and the drawing point it
// came from (for messages).
struct TracedCurves {
  std::vector<CleanCurve> curves;
  FlatSegments flat;
  SegmentArrangement arr;
  std::vector<std::vector<int>> cycle;
  std::vector<std::vector<Pass>> passes;
  std::vector<bool> is_cusp;
  std::vector<std::pair<int, int>> origin;  // (curve, original point index)
  Frame frame;
};

TracedCurves trace_curves(const LabeledDrawing& drawing) {
  TracedCurves tc;
  tc.curves = clean_curves(drawing);
  tc.flat = flatten(tc.curves);
  tc.frame = drawing.frame;
  tc.arr = arrange_segments(tc.flat.points, tc.flat.segments, tc.frame);
  const std::vector<CleanCurve>& curves = tc.curves;
  const SegmentArrangement& arr = tc.arr;
  const std::vector<int>& offset = tc.flat.offset;

  tc.cycle.resize(curves.size());
  for (size_t c = 0; c < curves.size(); ++c)
    for (size_t i = 0; i < curves[c].points.size(); ++i)
      for (int h : arr.segment_pieces[offset[c] + i]) tc.cycle[c].push_back(h);

  const int nv = static_cast<int>(arr.vertices.size());
  tc.passes.resize(nv);
  for (size_t c = 0; c < curves.size(); ++c)
    for (size_t j = 0; j < tc.cycle[c].size(); ++j)
      tc.passes[arr.halfedges[tc.cycle[c][j]].target].push_back(
          {static_cast<int>(c), static_cast<int>(j)});
  tc.is_cusp.assign(nv, false);
  tc.origin.assign(nv, {-1, -1});
  for (size_t c = 0; c < curves.size(); ++c) {
    for (size_t i = 0; i < curves[c].points.size(); ++i) {
      const int v = arr.point_vertex[offset[c] + i];
      if (tc.origin[v].first < 0) tc.origin[v] = {static_cast<int>(c), curves[c].original[i]};
    }
    for (int k : curves[c].cusps) tc.is_cusp[arr.point_vertex[offset[c] + k]] = true;
  }
  return tc;
}

Error error_at(const TracedCurves& tc, int v, const std::string& what) {
  const Vec2 p = tc.arr.vertices[v].point;
  return Error(what + " at " + tc.frame.where(p), tc.origin[v].first, tc.origin[v].second);
}
Error not_generic_at(const TracedCurves& tc, int v, const std::string& what) {
  return arrangement_detail::not_generic(what, tc.frame, tc.arr.vertices[v].point,
                                         tc.origin[v].first, tc.origin[v].second);
}

// Planar vertices: crossings, cusps, one artificial vertex per loop with neither. Returns the
// planar vertex of each arrangement vertex (-1: a regular point of one curve).
std::vector<int> add_planar_vertices(const TracedCurves& tc, PlanarArrangement& g) {
  const SegmentArrangement& arr = tc.arr;
  const int nv = static_cast<int>(arr.vertices.size());
  std::vector<int> planar_of(nv, -1);
  for (int v = 0; v < nv; ++v) {
    const size_t k = tc.passes[v].size();
    if (k > 2) throw not_generic_at(tc, v, std::to_string(k) + " contour strands meet");
    if (k == 2 && tc.is_cusp[v]) throw not_generic_at(tc, v, "a cusp lies on a crossing");
    if (k == 2 || tc.is_cusp[v]) {
      planar_of[v] = static_cast<int>(g.vertices.size());
      g.vertices.push_back({arr.vertices[v].point,
                            k == 2 ? PlanarVertex::Kind::Crossing : PlanarVertex::Kind::Cusp});
      g.vertex_origin.push_back(tc.origin[v]);
    }
  }
  for (size_t c = 0; c < tc.curves.size(); ++c) {
    bool has = false;
    for (int h : tc.cycle[c]) has = has || planar_of[arr.halfedges[h].target] >= 0;
    if (!has) {
      const int v = arr.halfedges[tc.cycle[c].back()].target;
      planar_of[v] = static_cast<int>(g.vertices.size());
      g.vertices.push_back({arr.vertices[v].point, PlanarVertex::Kind::Artificial});
      g.vertex_origin.push_back(tc.origin[v]);
    }
  }
  return planar_of;
}

// (label, visible) of each piece of a curve's cycle.
using PieceAttributes = std::vector<std::pair<int, bool>>;

// A change at a regular point right next to a computed crossing (the occluder's polyline lacks
// the crossing point, so the exact intersection falls just beside the occluded curve's point)
// moves onto the nearer crossing along the same input segment.
void snap_changes_to_crossings(const TracedCurves& tc, const std::vector<int>& cy,
                               PieceAttributes& piece) {
  const SegmentArrangement& arr = tc.arr;
  const int m = static_cast<int>(cy.size());
  auto at = [&](int j) { return ((j % m) + m) % m; };
  for (int j = 0; j < m; ++j) {
    const int v = arr.halfedges[cy[j]].target;
    if (tc.passes[v].size() != 1 || tc.is_cusp[v] || piece[j] == piece[at(j + 1)]) continue;
    const int seg_before = arr.halfedges[cy[j]].segment,
              seg_after = arr.halfedges[cy[at(j + 1)]].segment;
    int forward = -1, backward = -1;
    for (int t = j + 1; t <= j + m && arr.halfedges[cy[at(t)]].segment == seg_after; ++t)
      if (tc.passes[arr.halfedges[cy[at(t)]].target].size() == 2) {
        forward = t;
        break;
      }
    for (int t = j; t > j - m && arr.halfedges[cy[at(t)]].segment == seg_before; --t)
      if (tc.passes[arr.halfedges[cy[at(t)]].source].size() == 2) {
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
      for (int t = j + 1; t <= forward; ++t) piece[at(t)] = piece[j];
    else
      for (int t = backward; t <= j; ++t) piece[at(t)] = piece[at(j + 1)];
  }
}

// Label and visibility of every piece, from the input segment it lies on.
std::vector<PieceAttributes> piece_attributes(const TracedCurves& tc) {
  std::vector<PieceAttributes> piece(tc.curves.size());
  for (size_t c = 0; c < tc.curves.size(); ++c) {
    for (int h : tc.cycle[c]) {
      const auto [ci, si] = tc.flat.origin[tc.arr.halfedges[h].segment];
      piece[c].push_back({tc.curves[ci].label[si], tc.curves[ci].visible[si]});
    }
    snap_changes_to_crossings(tc, tc.cycle[c], piece[c]);
  }
  return piece;
}

// Planar edges: runs of half-edges between planar vertices, of one label and visibility.
// Returns the planar edge of each arrangement half-edge along a curve (-1 for the others).
std::vector<int> add_planar_edges(const TracedCurves& tc, const std::vector<int>& planar_of,
                                  const std::vector<PieceAttributes>& piece, PlanarArrangement& g) {
  const SegmentArrangement& arr = tc.arr;
  std::vector<int> arr_edge(arr.halfedges.size(), -1);
  for (size_t c = 0; c < tc.curves.size(); ++c) {
    const auto& cy = tc.cycle[c];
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
        throw error_at(
            tc, ah.source,
            vis != cur.visible
                ? arrangement_detail::kVisibilityChange
                : "the label changes where a contour has neither a cusp nor a crossing (R3)");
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
  return arr_edge;
}

// Faces with their boundary walks, the outgoing order at each planar vertex and the strands
// through it, all in planar half-edges.
void add_faces_and_stars(const TracedCurves& tc, const std::vector<int>& planar_of,
                         const std::vector<int>& arr_edge, PlanarArrangement& g) {
  const SegmentArrangement& arr = tc.arr;
  const int nv = static_cast<int>(arr.vertices.size());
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
  g.outgoing.resize(g.vertices.size());
  for (int v = 0; v < nv; ++v)
    if (planar_of[v] >= 0)
      for (int h : arr.vertices[v].outgoing) g.outgoing[planar_of[v]].push_back(planar_halfedge(h));
  g.strands.resize(g.vertices.size());
  for (int v = 0; v < nv; ++v) {
    if (planar_of[v] < 0) continue;
    for (const Pass& p : tc.passes[v]) {
      const auto& cy = tc.cycle[p.curve];
      g.strands[planar_of[v]].push_back(
          {arr_edge[cy[p.pos]], arr_edge[cy[(p.pos + 1) % cy.size()]]});
    }
  }
}

}  // namespace

PlanarArrangement arrange_exactly(const LabeledDrawing& drawing) {
  if (drawing.curves.empty()) throw Error("the drawing has no contours");
  const TracedCurves tc = trace_curves(drawing);
  PlanarArrangement g;
  g.frame = drawing.frame;
  const std::vector<int> planar_of = add_planar_vertices(tc, g);
  const std::vector<int> arr_edge = add_planar_edges(tc, planar_of, piece_attributes(tc), g);
  add_faces_and_stars(tc, planar_of, arr_edge, g);
  // Sheet counts (R0): n(left) = n(right) + 2, outside 0.
  if (!assign_sheet_counts(g)) throw Error(arrangement_detail::kInconsistentSheetCounts);
  return g;
}

}  // namespace smoothsketch
