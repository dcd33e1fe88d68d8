// SPDX-License-Identifier: GPL-3.0-or-later
// The CGAL translation unit for self-intersection tests: the CGAL PMP reference and the exact
// pair predicates the fast test (self_intersections_fast.cpp) uses.
#include "smoothsketch/self_intersections.hpp"

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>

#include <iterator>
#include <stdexcept>

#include "exact_face_pairs.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Face = Mesh::Face_index;

struct StopAfter {};

// Counts pairs and stops early once enough are found.
struct PairSink {
  std::vector<std::pair<int, int>>* out;
  size_t max_pairs;
  PairSink& operator*() { return *this; }
  PairSink& operator++() { return *this; }
  PairSink operator++(int) { return *this; }
  PairSink& operator=(const std::pair<Face, Face>& p) {
    out->emplace_back(static_cast<int>(p.first), static_cast<int>(p.second));
    if (max_pairs && out->size() >= max_pairs) throw StopAfter{};
    return *this;
  }
};

// Built face by face (Surface_mesh refuses a non-manifold or misoriented face), which costs
// far less than going through a polygon soup and its validity test.
Mesh surface_mesh(const TriMesh& tri) {
  Mesh mesh;
  mesh.reserve(tri.vertices.size(), 3 * tri.faces.size() / 2, tri.faces.size());
  for (const Vec3& v : tri.vertices) mesh.add_vertex(Point(v[0], v[1], v[2]));
  const auto nv = static_cast<int>(tri.vertices.size());
  for (const Tri& f : tri.faces) {
    for (int k : f)
      if (k < 0 || k >= nv)
        throw Error("self-intersection test: a face refers to a vertex that does not exist");
    if (mesh.add_face(Mesh::Vertex_index(f[0]), Mesh::Vertex_index(f[1]),
                      Mesh::Vertex_index(f[2])) == Mesh::null_face())
      throw Error("self-intersection test needs a manifold, consistently oriented mesh");
  }
  return mesh;
}

template <class FaceRange>
std::vector<std::pair<int, int>> pairs_within(const FaceRange& faces, const Mesh& mesh,
                                              size_t max_pairs) {
  std::vector<std::pair<int, int>> pairs;
  try {
    CGAL::Polygon_mesh_processing::self_intersections(faces, mesh, PairSink{&pairs, max_pairs});
  } catch (const StopAfter&) {
  }
  return pairs;
}
}  // namespace

std::vector<std::pair<int, int>> self_intersecting_pairs_reference(const TriMesh& tri,
                                                                   size_t max_pairs) {
  const Mesh mesh = surface_mesh(tri);
  return pairs_within(CGAL::faces(mesh), mesh, max_pairs);
}

std::vector<std::pair<int, int>> self_intersecting_pairs_touching_reference(
    const TriMesh& tri, const std::vector<int>& faces, size_t max_pairs) {
  const Mesh mesh = surface_mesh(tri);
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;
  auto box_of = [&](int f) {
    CGAL::Bbox_3 b;
    for (int v : tri.faces[f])
      b += CGAL::Bbox_3(tri.vertices[v][0], tri.vertices[v][1], tri.vertices[v][2],
                        tri.vertices[v][0], tri.vertices[v][1], tri.vertices[v][2]);
    return Box(b, f);
  };
  std::vector<char> chosen(tri.faces.size(), 0);
  std::vector<Box> moved, all;
  for (int f : faces)
    if (f >= 0 && static_cast<size_t>(f) < tri.faces.size() && !chosen[f]) {
      chosen[f] = 1;
      moved.push_back(box_of(f));
    }
  if (moved.empty()) return {};
  all.reserve(tri.faces.size());
  for (size_t f = 0; f < tri.faces.size(); ++f) all.push_back(box_of(static_cast<int>(f)));
  // Every face a moved face's box overlaps may meet it; pairs among those are tested exactly.
  std::vector<char> near = chosen;
  CGAL::box_intersection_d(moved.begin(), moved.end(), all.begin(), all.end(),
                           [&](const Box&, const Box& b) { near[b.info()] = 1; });
  std::vector<Face> range;
  for (size_t f = 0; f < near.size(); ++f)
    if (near[f]) range.push_back(Face(static_cast<Mesh::size_type>(f)));
  std::vector<std::pair<int, int>> out;
  for (auto [f, g] : pairs_within(range, mesh, 0)) {
    if (!chosen[f] && !chosen[g]) continue;  // both unmoved: outside the question asked
    out.emplace_back(f, g);
    if (max_pairs && out.size() >= max_pairs) break;
  }
  return out;
}

namespace eval {
namespace {
Point point(const Vec3& p) { return Point(p[0], p[1], p[2]); }
Kernel::Triangle_3 triangle(const Vec3 t[3]) {
  return Kernel::Triangle_3(point(t[0]), point(t[1]), point(t[2]));
}
}  // namespace

bool collinear_exact(const Vec3& p, const Vec3& q, const Vec3& r) {
  return CGAL::collinear(point(p), point(q), point(r));
}

bool edge_pair_overlaps(const Vec3& x, const Vec3& y, const Vec3& r, const Vec3& s) {
  const Point px = point(x), py = point(y), pr = point(r), ps = point(s);
  return CGAL::coplanar(px, py, pr, ps) &&
         CGAL::coplanar_orientation(px, py, pr, ps) == CGAL::POSITIVE;
}

bool vertex_pair_intersects(const Vec3 f[3], const Vec3 fo[2], const Vec3 g[3], const Vec3 go[2]) {
  return CGAL::do_intersect(triangle(f), Kernel::Segment_3(point(go[0]), point(go[1]))) ||
         CGAL::do_intersect(triangle(g), Kernel::Segment_3(point(fo[0]), point(fo[1])));
}

bool triangles_intersect(const Vec3 f[3], const Vec3 g[3]) {
  return CGAL::do_intersect(triangle(f), triangle(g));
}
}  // namespace eval

}  // namespace smoothsketch
