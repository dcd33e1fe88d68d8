// SPDX-License-Identifier: GPL-3.0-or-later
// The CGAL translation unit of the surface stage: isotropic remeshing with folds kept.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "smoothsketch/error.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VI = Mesh::Vertex_index;
using EI = Mesh::Edge_index;
using FI = Mesh::Face_index;
using Triangle = Kernel::Triangle_3;
using TriIt = std::vector<Triangle>::const_iterator;
using Tree =
    CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, TriIt>>>;

// Closest point on the vertex's own patch of the reference surface.
struct ProjectOntoReference {
  const Mesh* mesh;
  Mesh::Property_map<FI, int> patch;
  const std::vector<std::unique_ptr<Tree>>* trees;
  int zones;
  Kernel::Point_3 operator()(VI v) const {
    const Kernel::Point_3& p = mesh->point(v);
    const FI f = mesh->face(mesh->halfedge(v));
    const int id = f == Mesh::null_face() ? -1 : patch[f] / zones;
    if (id < 0 || id >= static_cast<int>(trees->size()) || !(*trees)[id]) return p;
    return (*trees)[id]->closest_point(p);
  }
};

// CGAL 5.5 has no sizing field: faces are grouped into zones of one target each (steps of
// sqrt 2 below the largest tmax); returns the number of zones.
int target_zones(const std::vector<double>& face_target, double tmax, std::vector<int>& zone) {
  zone.resize(face_target.size());
  int nzone = 1;
  for (size_t f = 0; f < face_target.size(); ++f) {
    const double ratio = tmax / std::clamp(face_target[f], tmax / 64, tmax);
    zone[f] = static_cast<int>(std::lround(2 * std::log2(ratio)));
    nzone = std::max(nzone, zone[f] + 1);
  }
  return nzone;
}

// A face's CGAL patch id is (patch, zone), so patch and zone borders both stay in place
// (split, never collapsed).
void add_faces(const TriMesh& in, const std::vector<int>& face_patch, const std::vector<int>& zone,
               int nzone, const std::vector<VI>& vmap, Mesh& mesh,
               Mesh::Property_map<FI, int>& patch) {
  for (size_t f = 0; f < in.faces.size(); ++f) {
    const Tri& tr = in.faces[f];
    const FI fi = mesh.add_face(vmap[tr[0]], vmap[tr[1]], vmap[tr[2]]);
    if (fi == Mesh::null_face()) throw Error("surface: remeshing needs a manifold, oriented mesh");
    patch[fi] = face_patch[f] * nzone + zone[f];
  }
}

void mark_folds(const EdgeTable& t, const std::vector<bool>& edge_is_fold,
                const std::vector<VI>& vmap, const Mesh& mesh, Mesh::Property_map<EI, bool>& ecst,
                Mesh::Property_map<VI, bool>& vcst) {
  for (size_t i = 0; i < t.edges.size(); ++i) {
    if (!edge_is_fold[i]) continue;
    const auto h = mesh.halfedge(vmap[t.edges[i][0]], vmap[t.edges[i][1]]);
    if (h == Mesh::null_halfedge()) continue;
    ecst[mesh.edge(h)] = true;
    vcst[vmap[t.edges[i][0]]] = vcst[vmap[t.edges[i][1]]] = true;
  }
}

// Each patch's reference triangles and their tree (which points into them).
struct ReferenceTrees {
  std::vector<std::vector<Triangle>> soup;
  std::vector<std::unique_ptr<Tree>> trees;
};

void build_reference_trees(const Reference& reference, ReferenceTrees& rt) {
  int npatch = 0;
  for (int p : reference.patch) npatch = std::max(npatch, p + 1);
  rt.soup.resize(npatch);
  for (size_t i = 0; i < reference.triangles.size(); ++i) {
    const auto& t = reference.triangles[i];
    const Triangle tri({t[0][0], t[0][1], t[0][2]}, {t[1][0], t[1][1], t[1][2]},
                       {t[2][0], t[2][1], t[2][2]});
    if (!tri.is_degenerate()) rt.soup[reference.patch[i]].push_back(tri);
  }
  rt.trees.resize(npatch);
  for (int p = 0; p < npatch; ++p)
    if (!rt.soup[p].empty()) {
      rt.trees[p] = std::make_unique<Tree>(rt.soup[p].cbegin(), rt.soup[p].cend());
      rt.trees[p]->accelerate_distance_queries();
    }
}

RemeshResult to_result(Mesh& mesh, const Mesh::Property_map<EI, bool>& ecst,
                       const Mesh::Property_map<FI, int>& patch, int nzone) {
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
    if (ecst[e])
      r.vertex_on_fold[id[mesh.vertex(e, 0)]] = r.vertex_on_fold[id[mesh.vertex(e, 1)]] = true;
  for (FI f : mesh.faces()) {
    Tri tr{};
    int k = 0;
    for (VI v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) tr[k++] = id[v];
    r.mesh.faces.push_back(tr);
    r.face_patch.push_back(patch[f] / nzone);
  }
  return r;
}
}  // namespace

RemeshResult isotropic_remesh(const TriMesh& in, const std::vector<int>& face_patch,
                              const std::vector<bool>& edge_is_fold, const EdgeTable& t,
                              double target_edge, int iterations, const Reference* reference) {
  return isotropic_remesh(in, face_patch, edge_is_fold, t,
                          std::vector<double>(in.faces.size(), target_edge), iterations, reference);
}

RemeshResult isotropic_remesh(const TriMesh& in, const std::vector<int>& face_patch,
                              const std::vector<bool>& edge_is_fold, const EdgeTable& t,
                              const std::vector<double>& face_target, int iterations,
                              const Reference* reference) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  Mesh mesh;
  std::vector<VI> vmap;
  vmap.reserve(in.vertices.size());
  for (const Vec3& v : in.vertices) vmap.push_back(mesh.add_vertex({v[0], v[1], v[2]}));
  // Remeshed zone by zone (see target_zones and add_faces).
  double tmax = 0;
  for (double x : face_target) tmax = std::max(tmax, x);
  if (!(tmax > 0)) throw Error("surface: remeshing needs a positive target edge length");
  std::vector<int> zone;
  const int nzone = target_zones(face_target, tmax, zone);
  auto patch = mesh.add_property_map<FI, int>("f:patch", 0).first;
  add_faces(in, face_patch, zone, nzone, vmap, mesh, patch);
  auto ecst = mesh.add_property_map<EI, bool>("e:fold", false).first;
  auto vcst = mesh.add_property_map<VI, bool>("v:fold", false).first;
  mark_folds(t, edge_is_fold, vmap, mesh, ecst, vcst);
  auto np = CGAL::parameters::number_of_iterations(iterations)
                .edge_is_constrained_map(ecst)
                .vertex_is_constrained_map(vcst)
                .face_patch_map(patch)
                .protect_constraints(false)
                .collapse_constraints(false)
                .relax_constraints(false);
  // Finest zone first: its border edges are split to its size, and the coarser zone next to
  // it then keeps those vertices (zone borders are never collapsed), a graded transition.
  auto remesh_patches = [&](const auto& params) {
    for (int z = nzone - 1; z >= 0; --z) {
      std::vector<FI> faces_of_zone;
      for (FI f : mesh.faces())
        if (patch[f] % nzone == z) faces_of_zone.push_back(f);
      if (!faces_of_zone.empty())
        PMP::isotropic_remeshing(faces_of_zone, tmax / std::pow(2.0, 0.5 * z), mesh, params);
    }
  };
  if (reference) {
    ReferenceTrees rt;
    build_reference_trees(*reference, rt);
    remesh_patches(np.projection_functor(ProjectOntoReference{&mesh, patch, &rt.trees, nzone}));
  } else {
    remesh_patches(np);
  }
  return to_result(mesh, ecst, patch, nzone);
}

}  // namespace smoothsketch::surface
