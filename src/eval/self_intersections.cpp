// The CGAL PMP translation unit for self-intersection tests.
#include "smoothsketch/self_intersections.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <stdexcept>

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
}  // namespace

std::vector<std::pair<int, int>> self_intersecting_pairs(const TriMesh& tri, size_t max_pairs) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Point> points;
  points.reserve(tri.vertices.size());
  for (const Vec3& v : tri.vertices) points.emplace_back(v[0], v[1], v[2]);
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(tri.faces.size());
  for (const Tri& f : tri.faces) polygons.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw Error("self-intersection test needs a manifold, consistently oriented mesh");
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  std::vector<std::pair<int, int>> pairs;
  try {
    PMP::self_intersections(CGAL::faces(mesh), mesh, PairSink{&pairs, max_pairs});
  } catch (const StopAfter&) {
  }
  return pairs;
}

}  // namespace smoothsketch
