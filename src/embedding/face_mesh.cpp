// SPDX-License-Identifier: GPL-3.0-or-later
// The embedding stage's only CGAL translation unit.
#include "face_mesh.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <map>
#include <unordered_map>

#include "smoothsketch/error.hpp"

namespace smoothsketch::embedding {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VInfo {
  int index = -1;  // input point, or -1 for a Steiner point
};
using Vb =
    CGAL::Triangulation_vertex_base_with_info_2<VInfo, K, CGAL::Delaunay_mesh_vertex_base_2<K>>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
// The contour segments are never split: they stay mesh edges, so the folds are exactly the
// given polylines (the drawing's, thinned: panel_mesh.cpp), and the cost of refining along them
// is saved (the caller subdivides segments longer than the target size beforehand).
using Mesher = CGAL::Delaunay_mesher_no_edge_refinement_2<CDT, Criteria>;
using VH = CDT::Vertex_handle;
using FH = CDT::Face_handle;

// Follows the constraint through Steiner points from `at` (coming from `from`) to an input point.
int input_end(const CDT& cdt, VH from, VH at) {
  while (at->info().index < 0) {
    VH next = nullptr;
    auto e = cdt.incident_edges(at), end = e;
    do {
      if (!cdt.is_infinite(*e) && cdt.is_constrained(*e)) {
        VH other = e->first->vertex(CDT::cw(e->second)) == at
                       ? e->first->vertex(CDT::ccw(e->second))
                       : e->first->vertex(CDT::cw(e->second));
        if (other != from) {
          next = other;
          break;
        }
      }
    } while (++e != end);
    if (next == nullptr) return -1;
    from = at;
    at = next;
  }
  return at->info().index;
}

// The input points, inserted in spatial order with a location hint (much faster than input
// order); their handles, by input index.
std::vector<VH> insert_points(CDT& cdt, const MeshInput& in) {
  std::vector<K::Point_2> pts;
  pts.reserve(in.points.size());
  for (Vec2 p : in.points) pts.emplace_back(p.x, p.y);
  const std::vector<K::Point_2>& const_pts = pts;
  std::vector<std::size_t> order(pts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  CGAL::Spatial_sort_traits_adapter_2<K, CGAL::Pointer_property_map<K::Point_2>::const_type> traits(
      CGAL::make_property_map(const_pts));
  CGAL::spatial_sort(order.begin(), order.end(), traits);
  std::vector<VH> handles(pts.size());
  FH hint;
  for (std::size_t i : order) {
    VH v = cdt.insert(pts[i], hint);
    if (v->info().index >= 0) throw Error("two contour points coincide");
    v->info().index = static_cast<int>(i);
    handles[i] = v;
    hint = v->face();
  }
  return handles;
}

// The contour segments as constraints; refused where they cross (or, when asked, where one
// passes through a point or two coincide).
void insert_segments(CDT& cdt, const MeshInput& in, const std::vector<VH>& handles) {
  for (const auto& s : in.segments) cdt.insert_constraint(handles[s[0]], handles[s[1]]);
  if (cdt.number_of_vertices() != in.points.size())
    throw Error("contour segments intersect where the paneling has no vertex");
  if (in.segments_must_be_edges) {
    std::vector<std::pair<int, int>> ends;
    ends.reserve(in.segments.size());
    for (const auto& s : in.segments) {
      if (!cdt.is_edge(handles[s[0]], handles[s[1]]))
        throw Error("a contour segment passes through another contour point");
      ends.push_back(std::minmax(s[0], s[1]));
    }
    // Two contours thinned onto one segment (a thin lens between two crossings) would share
    // that edge, and the face between them would get no triangles.
    std::sort(ends.begin(), ends.end());
    if (std::adjacent_find(ends.begin(), ends.end()) != ends.end())
      throw Error("two contour segments coincide");
  }
}

// Mark the meshed regions: flood from each constraint's sides across unconstrained edges.
void mark_meshed_regions(CDT& cdt, const MeshInput& in, const std::vector<VH>& handles) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->set_in_domain(false);
  std::unordered_map<const void*, bool> marked;
  std::vector<std::pair<FH, bool>> stack;
  for (size_t s = 0; s < in.segments.size(); ++s) {
    FH f;
    int i;
    VH a = handles[in.segments[s][0]], b = handles[in.segments[s][1]];
    if (!cdt.is_edge(a, b, f, i)) continue;
    FH left = f->vertex(CDT::ccw(i)) == a ? f : f->neighbor(i);
    FH right = left == f ? f->neighbor(i) : f;
    stack.push_back({left, in.meshed[s][0]});
    stack.push_back({right, in.meshed[s][1]});
  }
  while (!stack.empty()) {
    auto [f, mark] = stack.back();
    stack.pop_back();
    if (cdt.is_infinite(f) || !marked.emplace(&*f, mark).second) continue;
    f->set_in_domain(mark);
    for (int i = 0; i < 3; ++i)
      if (!cdt.is_constrained({f, i})) stack.push_back({f->neighbor(i), mark});
  }
}

// Numbers the Steiner points after the input points (provisionally encoded as -2 - index,
// which keeps them "Steiner") and appends them to out.points.
void add_steiner_points(CDT& cdt, MeshOutput& out) {
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (v->info().index >= 0) continue;
    v->info().index = -2 - static_cast<int>(out.points.size());  // provisional, keeps it "Steiner"
    out.points.push_back({v->point().x(), v->point().y()});
    out.on_segment.push_back(-1);
  }
}

int index_of(VH v) { return v->info().index >= 0 ? v->info().index : -2 - v->info().index; }

// Steiner points on constraints: the input segment they split.
void locate_steiner_points(const CDT& cdt, const MeshInput& in, MeshOutput& out) {
  std::map<std::pair<int, int>, int> segment_of;
  for (size_t s = 0; s < in.segments.size(); ++s)
    segment_of[std::minmax(in.segments[s][0], in.segments[s][1])] = static_cast<int>(s);
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (v->info().index >= 0) continue;
    std::vector<VH> ends;
    auto e = cdt.incident_edges(v), end = e;
    do {
      if (!cdt.is_infinite(*e) && cdt.is_constrained(*e)) {
        VH other = e->first->vertex(CDT::cw(e->second)) == VH(v)
                       ? e->first->vertex(CDT::ccw(e->second))
                       : e->first->vertex(CDT::cw(e->second));
        ends.push_back(other);
      }
    } while (++e != end);
    if (ends.empty()) continue;
    if (ends.size() != 2)
      throw Error("internal: a Steiner point lies on " + std::to_string(ends.size()) +
                  " constraints");
    const int a = input_end(cdt, v, ends[0]), b = input_end(cdt, v, ends[1]);
    auto it = segment_of.find(std::minmax(a, b));
    if (it == segment_of.end()) throw Error("internal: a Steiner point on no input segment");
    out.on_segment[index_of(v)] = it->second;
  }
}
}  // namespace

MeshOutput mesh_regions(const MeshInput& in) {
  CDT cdt;
  const std::vector<VH> handles = insert_points(cdt, in);
  insert_segments(cdt, in, handles);
  mark_meshed_regions(cdt, in, handles);
  Mesher mesher(cdt, Criteria(in.shape_bound, in.max_edge));
  mesher.init(true);
  mesher.refine_mesh();

  MeshOutput out;
  out.points = in.points;
  out.on_segment.assign(in.points.size(), -1);
  add_steiner_points(cdt, out);
  locate_steiner_points(cdt, in, out);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain())
      out.triangles.push_back(
          {index_of(f->vertex(0)), index_of(f->vertex(1)), index_of(f->vertex(2))});
  return out;
}

}  // namespace smoothsketch::embedding
