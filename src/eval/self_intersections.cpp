// The CGAL PMP translation unit for self-intersection tests.
#include "smoothsketch/self_intersections.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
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
  // Built face by face (Surface_mesh refuses a non-manifold or misoriented face), which costs
  // far less than going through a polygon soup and its validity test.
  Mesh mesh;
  mesh.reserve(tri.vertices.size(), 3 * tri.faces.size() / 2, tri.faces.size());
  for (const Vec3& v : tri.vertices) mesh.add_vertex(Point(v[0], v[1], v[2]));
  const auto nv = static_cast<int>(tri.vertices.size());
  for (const Tri& f : tri.faces) {
    for (int k : f)
      if (k < 0 || k >= nv) throw Error("self-intersection test: a face refers to a vertex that does not exist");
    if (mesh.add_face(Mesh::Vertex_index(f[0]), Mesh::Vertex_index(f[1]), Mesh::Vertex_index(f[2])) == Mesh::null_face())
      throw Error("self-intersection test needs a manifold, consistently oriented mesh");
  }
  std::vector<std::pair<int, int>> pairs;
  try {
    PMP::self_intersections(CGAL::faces(mesh), mesh, PairSink{&pairs, max_pairs});
  } catch (const StopAfter&) {
  }
  return pairs;
}

}  // namespace smoothsketch
