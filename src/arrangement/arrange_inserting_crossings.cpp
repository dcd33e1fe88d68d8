// SPDX-License-Identifier: GPL-3.0-or-later
// The floating-point builder: crossings inserted as shared points, the curves split into edges
// at crossings and cusps, half-edges linked around each vertex by angle, faces from the walks'
// signed areas (holes placed by point-in-polygon).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "not_generic.hpp"
#include "polygon.hpp"
#include "segment_crossings.hpp"
#include "smoothsketch/arrangement.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch {

namespace {

// A hole's test point lies this fraction of its first segment's length to the segment's left:
// inside the face it bounds, clear of every other edge.
constexpr double kSideStep = 1e-4;

// Curves of at least 3 points, one visible flag per segment, no zero-length segment.
void check_curves(const LabeledDrawing& in) {
  for (int c = 0; c < static_cast<int>(in.curves.size()); ++c) {
    const auto& P = in.curves[c].points;
    const size_t n = P.size();
    if (n < 3) throw Error("a completed curve has fewer than 3 points", c);
    if (in.curves[c].visible.size() != n)
      throw Error("a completed curve needs one visible flag per segment", c);
    for (size_t i = 0; i < n; ++i)
      if (P[i] == P[(i + 1) % n])
        throw Error("a completed curve has a zero-length segment", c, static_cast<int>(i));
  }
}

// The curves with every crossing inserted after its segment's start point, in order along it.
LabeledDrawing with_crossings(const LabeledDrawing& in, double min_sine) {
  const int nc = static_cast<int>(in.curves.size());
  std::vector<std::vector<Vec2>> pts(nc);
  for (int c = 0; c < nc; ++c) pts[c] = in.curves[c].points;
  const auto xs = arrangement_detail::find_crossings(pts, in.frame, min_sine);
  std::vector<std::vector<std::vector<std::pair<double, Vec2>>>> cuts(nc);
  for (int c = 0; c < nc; ++c) cuts[c].resize(pts[c].size());
  for (const auto& x : xs) {
    cuts[x.ca][x.sa].push_back({x.ta, x.p});
    cuts[x.cb][x.sb].push_back({x.tb, x.p});
  }
  LabeledDrawing out;
  out.frame = in.frame;
  out.curves.resize(nc);
  for (int c = 0; c < nc; ++c) {
    const LabeledCurve& src = in.curves[c];
    LabeledCurve& dst = out.curves[c];
    std::vector<int> new_index(pts[c].size());
    for (size_t i = 0; i < pts[c].size(); ++i) {
      new_index[i] = static_cast<int>(dst.points.size());
      dst.points.push_back(pts[c][i]);
      dst.visible.push_back(src.visible[i]);
      auto& cs = cuts[c][i];
      std::sort(cs.begin(), cs.end(), [](auto& a, auto& b) { return a.first < b.first; });
      for (auto& [t, p] : cs) {
        if (p == dst.points.back())
          throw arrangement_detail::not_generic("two crossings coincide", in.frame, p);
        dst.points.push_back(p);
        dst.visible.push_back(src.visible[i]);
      }
    }
    for (int k : src.cusps) dst.cusps.push_back(new_index.at(k));
    dst.label.assign(dst.points.size(), 0);
  }
  return out;
}

// Which planar vertex each curve point is (-1 for none), and the (curve, point) strands of each.
struct VertexIndex {
  std::vector<int> flat, offset;
  std::vector<std::vector<std::pair<int, int>>> passes;
  int& at(int curve, int index) { return flat[offset[curve] + index]; }
};

// Crossings (points shared by two strands: T-points and inserted crossings) in the order of
// their first strand, then cusps, then one artificial vertex per loop with neither.
VertexIndex find_vertices(LabeledDrawing& d, PlanarArrangement& g) {
  const int nc = static_cast<int>(d.curves.size());
  VertexIndex V;
  V.offset.resize(nc + 1, 0);
  for (int c = 0; c < nc; ++c)
    V.offset[c + 1] = V.offset[c] + static_cast<int>(d.curves[c].points.size());
  V.flat.assign(V.offset[nc], -1);
  struct KeyHash {
    size_t operator()(const std::pair<double, double>& k) const {
      uint64_t a, b;
      std::memcpy(&a, &k.first, 8);
      std::memcpy(&b, &k.second, 8);
      return std::hash<uint64_t>()(a * 0x9E3779B97F4A7C15ull ^ b);
    }
  };
  std::unordered_map<std::pair<double, double>, std::vector<std::pair<int, int>>, KeyHash> where;
  for (int c = 0; c < nc; ++c) {
    const auto& P = d.curves[c].points;
    for (int i = 0; i < static_cast<int>(P.size()); ++i) where[{P[i].x, P[i].y}].push_back({c, i});
  }
  std::vector<std::vector<std::pair<int, int>>> crossings;
  for (auto& [key, list] : where) {
    if (list.size() < 2) continue;
    if (list.size() > 2)
      throw arrangement_detail::not_generic(std::to_string(list.size()) + " contour strands meet",
                                            d.frame, {key.first, key.second});
    crossings.push_back(list);
  }
  std::sort(crossings.begin(), crossings.end(),
            [](const auto& a, const auto& b) { return a[0] < b[0]; });  // not the hash map's order
  auto add = [&](int c, int i, PlanarVertex::Kind kind) {
    g.vertices.push_back({d.curves[c].points[i], kind});
    g.vertex_origin.push_back({c, i});
    V.passes.push_back({{c, i}});
    return V.at(c, i) = static_cast<int>(g.vertices.size()) - 1;
  };
  for (const auto& list : crossings) {
    const int v = add(list[0].first, list[0].second, PlanarVertex::Kind::Crossing);
    V.at(list[1].first, list[1].second) = v;
    V.passes[v].push_back(list[1]);
  }
  for (int c = 0; c < nc; ++c)
    for (int k : d.curves[c].cusps) {
      if (V.at(c, k) >= 0)
        throw arrangement_detail::not_generic("a cusp lies on a crossing", d.frame,
                                              d.curves[c].points[k], c, k);
      add(c, k, PlanarVertex::Kind::Cusp);
    }
  for (int c = 0; c < nc; ++c) {
    auto& curve = d.curves[c];
    for (int i = 0; i < static_cast<int>(curve.points.size()); ++i) {
      const int v = V.at(c, i);
      if (v >= 0 && g.vertices[v].kind == PlanarVertex::Kind::Crossing)
        curve.crossings.push_back(i);
    }
  }
  return V;
}

// Edges between consecutive vertices of each curve; fills the strands.
void find_edges(ArrangedDrawing& out, VertexIndex& V) {
  PlanarArrangement& g = out.arrangement;
  const LabeledDrawing& d = out.drawing;
  for (int c = 0; c < static_cast<int>(d.curves.size()); ++c) {
    const auto& curve = d.curves[c];
    const int n = static_cast<int>(curve.points.size());
    std::vector<int> ev;
    for (int i = 0; i < n; ++i)
      if (V.at(c, i) >= 0) ev.push_back(i);
    if (ev.empty()) {
      g.vertices.push_back({curve.points[0], PlanarVertex::Kind::Artificial});
      g.vertex_origin.push_back({c, 0});
      V.passes.push_back({{c, 0}});
      V.at(c, 0) = static_cast<int>(g.vertices.size()) - 1;
      ev.push_back(0);
    }
    for (size_t k = 0; k < ev.size(); ++k) {
      const int begin = ev[k], end = ev[(k + 1) % ev.size()];
      PlanarEdge e;
      e.curve = c;
      e.from = V.at(c, begin);
      e.to = V.at(c, end);
      e.visible = curve.visible[begin];
      e.polyline.push_back(curve.points[begin]);
      for (int i = begin;; i = (i + 1) % n) {
        if (curve.visible[i] != e.visible)
          throw Error(std::string(arrangement_detail::kVisibilityChange) + " at " +
                          d.frame.where(curve.points[i]),
                      c, i);
        e.polyline.push_back(curve.points[(i + 1) % n]);
        if ((i + 1) % n == end) break;
      }
      out.edge_first_point.push_back(begin);
      g.edges.push_back(std::move(e));
    }
  }
  std::vector<std::vector<int>> in(g.vertices.size()), leaving(g.vertices.size());
  for (size_t v = 0; v < g.vertices.size(); ++v) {
    in[v].assign(V.passes[v].size(), -1);
    leaving[v].assign(V.passes[v].size(), -1);
  }
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    const PlanarEdge& pe = g.edges[e];
    const auto& P = d.curves[pe.curve].points;
    const int end = (out.edge_first_point[e] + static_cast<int>(pe.polyline.size()) - 1) %
                    static_cast<int>(P.size());
    for (size_t q = 0; q < V.passes[pe.from].size(); ++q)
      if (V.passes[pe.from][q] == std::pair(pe.curve, out.edge_first_point[e]))
        leaving[pe.from][q] = e;
    for (size_t q = 0; q < V.passes[pe.to].size(); ++q)
      if (V.passes[pe.to][q] == std::pair(pe.curve, end)) in[pe.to][q] = e;
  }
  g.strands.assign(g.vertices.size(), {});
  for (size_t v = 0; v < g.vertices.size(); ++v)
    for (size_t q = 0; q < V.passes[v].size(); ++q)
      g.strands[v].push_back({in[v][q], leaving[v][q]});
}

// Half-edges linked around each vertex (face on the left), walks, and the faces they bound.
void find_faces(PlanarArrangement& g) {
  const int nh = 2 * static_cast<int>(g.edges.size());
  std::vector<double> angle(nh);
  for (int h = 0; h < nh; ++h) {
    const auto& p = g.edges[halfedge_edge(h)].polyline;
    const size_t n = p.size();
    const Vec2 d = halfedge_forward(h) ? p[1] - p[0] : p[n - 2] - p[n - 1];
    angle[h] = std::atan2(d.y, d.x);
  }
  g.outgoing.assign(g.vertices.size(), {});
  for (int h = 0; h < nh; ++h) g.outgoing[halfedge_source(g, h)].push_back(h);
  std::vector<int> pos(nh);
  for (auto& list : g.outgoing) {
    std::sort(list.begin(), list.end(), [&](int a, int b) { return angle[a] < angle[b]; });
    for (size_t k = 0; k < list.size(); ++k) pos[list[k]] = static_cast<int>(k);
  }
  std::vector<int> next(nh);
  for (int h = 0; h < nh; ++h) {
    const auto& list = g.outgoing[halfedge_target(g, h)];
    next[h] = list[(pos[h ^ 1] + list.size() - 1) % list.size()];  // clockwise after the twin
  }
  std::vector<int> walk_of(nh, -1);
  std::vector<std::vector<int>> walks;
  std::vector<double> area;
  std::vector<std::vector<Vec2>> polys;
  for (int h0 = 0; h0 < nh; ++h0) {
    if (walk_of[h0] >= 0) continue;
    std::vector<int> walk;
    for (int h = h0; walk_of[h] < 0; h = next[h]) {
      walk_of[h] = static_cast<int>(walks.size());
      walk.push_back(h);
    }
    std::vector<Vec2> poly = walk_polygon(g, walk);
    double a = 0;
    for (size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
    area.push_back(a / 2);
    polys.push_back(std::move(poly));
    walks.push_back(std::move(walk));
  }
  // Each positive walk bounds one face; the others are holes of the smallest positive walk
  // around them, or belong to the unbounded face.
  const int nw = static_cast<int>(walks.size());
  std::vector<int> walk_face(nw, -1);
  for (int w = 0; w < nw; ++w)
    if (area[w] > 0) {
      walk_face[w] = static_cast<int>(g.faces.size());
      g.faces.push_back({{walks[w]}, 0, 1, false});
    }
  g.unbounded_face = static_cast<int>(g.faces.size());
  g.faces.push_back({{}, 0, 1, true});
  for (int w = 0; w < nw; ++w) {
    if (area[w] > 0) continue;
    const auto& p = g.edges[halfedge_edge(walks[w][0])].polyline;
    const Vec2 a = halfedge_forward(walks[w][0]) ? p[0] : p.back();
    const Vec2 b = halfedge_forward(walks[w][0]) ? p[1] : p[p.size() - 2];
    const Vec2 test = 0.5 * (a + b) + kSideStep * norm(b - a) * left_normal(normalized(b - a));
    int best = -1;
    for (int v = 0; v < nw; ++v)
      if (area[v] > 0 && (best < 0 || area[v] < area[best]) &&
          core_detail::point_in_polygon(polys[v], test))
        best = v;
    const int f = best < 0 ? g.unbounded_face : walk_face[best];
    walk_face[w] = f;
    g.faces[f].boundary.push_back(walks[w]);
  }
  for (PlanarFace& f : g.faces)
    f.euler = 2 - static_cast<int>(f.boundary.size()) - (f.unbounded ? 1 : 0);
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    g.edges[e].left_face = walk_face[walk_of[2 * e]];
    g.edges[e].right_face = walk_face[walk_of[2 * e + 1]];
  }
}

}  // namespace

ArrangedDrawing arrange_inserting_crossings(const LabeledDrawing& in, double min_sine) {
  check_curves(in);
  ArrangedDrawing out;
  out.drawing = with_crossings(in, min_sine);
  out.arrangement.frame = in.frame;
  VertexIndex V = find_vertices(out.drawing, out.arrangement);
  find_edges(out, V);
  find_faces(out.arrangement);
  if (!assign_sheet_counts(out.arrangement))
    throw Error(arrangement_detail::kInconsistentSheetCounts);
  return out;
}

}  // namespace smoothsketch
