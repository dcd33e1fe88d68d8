// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit that includes CGAL's arrangement headers.
#include "exact_segments.hpp"
#include "not_generic.hpp"

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <unordered_map>

#include "smoothsketch/error.hpp"

namespace smoothsketch::arrangement_detail {

namespace {
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using SegmentTraits = CGAL::Arr_segment_traits_2<Kernel>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<SegmentTraits, int>;
using Arr = CGAL::Arrangement_2<Traits>;
using Point = Kernel::Point_2;

struct PairHash {
  size_t operator()(const std::pair<double, double>& p) const {
    return std::hash<double>()(p.first) * 1000003u ^ std::hash<double>()(p.second);
  }
};

// Ids of the arrangement's vertices, half-edges and faces, in CGAL's iteration order.
struct HandleIds {
  std::unordered_map<const void*, int> vid, hid, fid;
};

// Numbers the handles, copying the vertices' points (rounded to double).
HandleIds number_handles(const Arr& arr, SegmentArrangement& out) {
  HandleIds ids;
  auto& [vid, hid, fid] = ids;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    vid[&*v] = static_cast<int>(out.vertices.size());
    out.vertices.push_back(
        {{CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y())}, {}});
  }
  for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h)
    hid[&*h] = static_cast<int>(hid.size());
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f)
    fid[&*f] = static_cast<int>(fid.size());
  return ids;
}

// Each half-edge's ends, twin, next, face and input segment, and whether it runs along the
// segment; refused where two segments overlap (said in `frame`'s drawing coordinates).
void copy_halfedges(const Arr& arr, const std::vector<Point>& exact,
                    const std::vector<std::array<int, 2>>& segments, const Frame& frame,
                    HandleIds& ids, SegmentArrangement& out) {
  auto& [vid, hid, fid] = ids;
  out.halfedges.resize(hid.size());
  for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h) {
    const auto& data = h->curve().data();
    if (data.size() != 1) {  // two input segments along this edge: they overlap there
      const Vec2 s = out.vertices[vid[&*h->source()]].point,
                 t = out.vertices[vid[&*h->target()]].point;
      throw not_generic("two contours overlap", frame, 0.5 * (s + t));
    }
    ArrHalfedge& o = out.halfedges[hid[&*h]];
    o.source = vid[&*h->source()];
    o.target = vid[&*h->target()];
    o.twin = hid[&*h->twin()];
    o.next = hid[&*h->next()];
    o.face = fid[&*h->face()];
    o.segment = data.front();
    const auto& seg = segments[o.segment];
    const bool seg_left_to_right = CGAL::compare_xy(exact[seg[0]], exact[seg[1]]) == CGAL::SMALLER;
    o.along = (h->direction() == CGAL::ARR_LEFT_TO_RIGHT) == seg_left_to_right;
  }
}

// Each vertex's outgoing half-edges, counter-clockwise, and each face's boundary cycles.
void copy_incidences(const Arr& arr, HandleIds& ids, SegmentArrangement& out) {
  auto& [vid, hid, fid] = ids;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    // incident_halfedges() runs clockwise over the half-edges ending at v; their twins leave v.
    std::vector<int> cw;
    auto c = v->incident_halfedges(), end = c;
    if (c != nullptr) do {
        cw.push_back(hid[&*c->twin()]);
      } while (++c != end);
    out.vertices[vid[&*v]].outgoing.assign(cw.rbegin(), cw.rend());
  }
  out.faces.resize(fid.size());
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    ArrFace& o = out.faces[fid[&*f]];
    o.unbounded = f->is_unbounded();
    if (f->has_outer_ccb()) o.ccbs.push_back(hid[&*f->outer_ccb()]);
    for (auto i = f->inner_ccbs_begin(); i != f->inner_ccbs_end(); ++i) o.ccbs.push_back(hid[&**i]);
  }
}

// Input points are arrangement vertices with the same coordinates.
void match_input_points(const std::vector<Vec2>& points, SegmentArrangement& out) {
  std::unordered_map<std::pair<double, double>, int, PairHash> by_point;
  for (size_t v = 0; v < out.vertices.size(); ++v)
    by_point[{out.vertices[v].point.x, out.vertices[v].point.y}] = static_cast<int>(v);
  out.point_vertex.resize(points.size(), -1);
  for (size_t p = 0; p < points.size(); ++p) {
    auto it = by_point.find({points[p].x, points[p].y});
    if (it != by_point.end()) out.point_vertex[p] = it->second;
  }
}

// Chain each segment's pieces from its source point.
void chain_segment_pieces(const std::vector<std::array<int, 2>>& segments,
                          SegmentArrangement& out) {
  std::vector<std::vector<int>> along_pieces(segments.size());
  for (size_t h = 0; h < out.halfedges.size(); ++h)
    if (out.halfedges[h].along)
      along_pieces[out.halfedges[h].segment].push_back(static_cast<int>(h));
  out.segment_pieces.resize(segments.size());
  for (size_t s = 0; s < segments.size(); ++s) {
    auto& pieces = along_pieces[s];
    int at = out.point_vertex[segments[s][0]];
    const int end = out.point_vertex[segments[s][1]];
    while (at != end) {
      auto it = std::find_if(pieces.begin(), pieces.end(),
                             [&](int h) { return out.halfedges[h].source == at; });
      if (it == pieces.end() || at < 0)
        throw Error("internal: cannot chain the pieces of segment " + std::to_string(s));
      out.segment_pieces[s].push_back(*it);
      at = out.halfedges[*it].target;
    }
  }
}
}  // namespace

SegmentArrangement arrange_segments(const std::vector<Vec2>& points,
                                    const std::vector<std::array<int, 2>>& segments,
                                    const Frame& frame) {
  std::vector<Point> exact;
  exact.reserve(points.size());
  for (Vec2 p : points) exact.emplace_back(p.x, p.y);
  std::vector<Traits::Curve_2> curves;
  curves.reserve(segments.size());
  for (size_t s = 0; s < segments.size(); ++s)
    curves.emplace_back(SegmentTraits::Curve_2(exact[segments[s][0]], exact[segments[s][1]]),
                        static_cast<int>(s));
  Arr arr;
  CGAL::insert(arr, curves.begin(), curves.end());

  SegmentArrangement out;
  HandleIds ids = number_handles(arr, out);
  copy_halfedges(arr, exact, segments, frame, ids, out);
  copy_incidences(arr, ids, out);
  match_input_points(points, out);
  chain_segment_pieces(segments, out);
  return out;
}

}  // namespace smoothsketch::arrangement_detail
