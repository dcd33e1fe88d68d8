// The CGAL translation unit of the surface stage: isotropic remeshing with folds kept.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include "smoothsketch/error.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VI = Mesh::Vertex_index;
using EI = Mesh::Edge_index;
using FI = Mesh::Face_index;
}  // namespace

RemeshResult isotropic_remesh(const TriMesh& in, const std::vector<int>& face_patch,
                              const std::vector<bool>& edge_is_fold, const EdgeTable& t,
                              double target_edge, int iterations) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  Mesh mesh;
  std::vector<VI> vmap;
  vmap.reserve(in.vertices.size());
  for (const Vec3& v : in.vertices) vmap.push_back(mesh.add_vertex({v[0], v[1], v[2]}));
  auto patch = mesh.add_property_map<FI, int>("f:patch", 0).first;
  for (size_t f = 0; f < in.faces.size(); ++f) {
    const Tri& tr = in.faces[f];
    const FI fi = mesh.add_face(vmap[tr[0]], vmap[tr[1]], vmap[tr[2]]);
    if (fi == Mesh::null_face()) throw Error("surface: remeshing needs a manifold, oriented mesh");
    patch[fi] = face_patch[f];
  }
  auto ecst = mesh.add_property_map<EI, bool>("e:fold", false).first;
  auto vcst = mesh.add_property_map<VI, bool>("v:fold", false).first;
  for (size_t i = 0; i < t.edges.size(); ++i) {
    if (!edge_is_fold[i]) continue;
    const auto h = mesh.halfedge(vmap[t.edges[i][0]], vmap[t.edges[i][1]]);
    if (h == Mesh::null_halfedge()) continue;
    ecst[mesh.edge(h)] = true;
    vcst[vmap[t.edges[i][0]]] = vcst[vmap[t.edges[i][1]]] = true;
  }
  PMP::isotropic_remeshing(faces(mesh), target_edge, mesh,
                           CGAL::parameters::number_of_iterations(iterations)
                               .edge_is_constrained_map(ecst)
                               .vertex_is_constrained_map(vcst)
                               .face_patch_map(patch)
                               .protect_constraints(false)
                               .collapse_constraints(false)
                               .relax_constraints(false));
  mesh.collect_garbage();
  RemeshResult r;
  std::vector<int> id(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), -1);
  for (VI v : mesh.vertices()) {
    id[v] = static_cast<int>(r.mesh.vertices.size());
    const auto& p = mesh.point(v);
    r.mesh.vertices.push_back({p.x(), p.y(), p.z()});
  }
  r.vertex_on_fold.assign(r.mesh.vertices.size(), false);
  for (EI e : mesh.edges())
    if (ecst[e]) r.vertex_on_fold[id[mesh.vertex(e, 0)]] = r.vertex_on_fold[id[mesh.vertex(e, 1)]] = true;
  for (FI f : mesh.faces()) {
    Tri tr{};
    int k = 0;
    for (VI v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) tr[k++] = id[v];
    r.mesh.faces.push_back(tr);
    r.face_patch.push_back(patch[f]);
  }
  return r;
}

}  // namespace smoothsketch::surface
