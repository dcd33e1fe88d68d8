// SPDX-License-Identifier: GPL-3.0-or-later
// embed: cluster depths -> edge depths -> harmonic panel depths -> one stitched closed mesh.
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "cluster_depths.hpp"
#include "panel_mesh.hpp"
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch {

namespace {
using embedding::CornerRef;
using embedding::PanelMesh;
using embedding::Site;

// The cotangent weights' half-angle tangents are clamped here, so a near-flat triangle (angle
// ~ pi) cannot overflow; any positive value keeps the maximum principle.
constexpr double kMaxHalfTan = 1e6;

// The point of M a triangle corner is in panel (face, sheet): a cluster, a point of an M-edge,
// or (for interior sites) the panel's own copy of the site.
struct MPoint {
  enum class Kind { Cluster, EdgePoint, Interior } kind;
  int id;        // cluster, M-edge or panel
  double depth;  // known for Cluster and EdgePoint
};

MPoint resolve(const PanelComplex& pc, const PanelMesh& pm, const std::vector<double>& zc,
               const CornerRef& r, int panel, int sheet) {
  const Site& s = pm.sites[r.site];
  switch (s.kind) {
    case Site::Kind::Vertex: {
      const int c = pc.corner_clusters[r.corner][sheet];
      return {MPoint::Kind::Cluster, c, zc[c]};
    }
    case Site::Kind::Edge: {
      const int m = pc.side_sheet_edge[r.halfedge][sheet];
      const SheetEdge& se = pc.sheet_edges[m];
      return {MPoint::Kind::EdgePoint, m,
              (1 - s.lambda) * zc[se.from_cluster] + s.lambda * zc[se.to_cluster]};
    }
    default: return {MPoint::Kind::Interior, panel, 0.0};
  }
}

double angle_at(Vec2 p, Vec2 a, Vec2 b) {
  return std::atan2(std::abs(cross(a - p, b - p)), dot(a - p, b - p));
}

// The harmonic depths' system: the matrix's entries and a right-hand side per sheet index,
// then one for the separating bump (the last column).
struct HarmonicSystem {
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::MatrixXd rhs;
};

// Harmonic depths: one matrix over all interior sites, one right-hand side per sheet index
// plus one for the separating bump. Weights are mean-value weights symmetrized over each edge,
// W_ij = (tan(a_i/2) + tan(a_j/2)) / |x_i - x_j| per triangle, which are always positive
// (cotangent weights are not), so each interior depth is a positive-weight average of its
// neighbours: the maximum principle that keeps a stack's panels apart. Symmetric, so LDLT.
HarmonicSystem harmonic_system(const PanelComplex& pc, const PanelMesh& pm,
                               const embedding::ClusterDepths& cd, int max_sheets,
                               const EmbeddingOptions& options) {
  const int ni = pm.interior_sites;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(9 * pm.triangles.size());
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(ni, max_sheets + 1);  // last column: bump
  for (size_t t = 0; t < pm.triangles.size(); ++t) {
    options.deadline.poll("embedding: harmonic panel system");
    const auto& tri = pm.triangles[t];
    const int n = pc.faces[pm.triangle_face[t]].sheets;
    Vec2 x[3];
    double half_tan[3];
    for (int j = 0; j < 3; ++j) x[j] = pm.sites[tri[j].site].position;
    for (int j = 0; j < 3; ++j)
      half_tan[j] =
          std::min(kMaxHalfTan, std::tan(0.5 * angle_at(x[j], x[(j + 1) % 3], x[(j + 2) % 3])));
    for (int j = 0; j < 3; ++j) {
      const int a = j, b = (j + 1) % 3;
      const double len = norm(x[b] - x[a]);
      const double w = (half_tan[a] + half_tan[b]) / len;
      for (auto [p, q] : {std::pair{a, b}, std::pair{b, a}}) {
        const Site& sp = pm.sites[tri[p].site];
        if (sp.kind != Site::Kind::Interior) continue;
        const Site& sq = pm.sites[tri[q].site];
        trip.push_back({sp.interior, sp.interior, w});
        rhs(sp.interior, max_sheets) += w * len * len;
        if (sq.kind == Site::Kind::Interior)
          trip.push_back({sp.interior, sq.interior, -w});
        else
          for (int i = 0; i < n; ++i)
            rhs(sp.interior, i) += w * resolve(pc, pm, cd.z, tri[q], -1, i).depth;
      }
    }
  }
  return {std::move(trip), std::move(rhs)};
}

// The interior sites' depths, a column per right-hand side of `hs`.
Eigen::MatrixXd harmonic_depths(const HarmonicSystem& hs, int ni, const EmbeddingOptions& options) {
  const auto& [trip, rhs] = hs;
  Eigen::MatrixXd z(ni, rhs.cols());
  if (ni > 0) {
    Eigen::SparseMatrix<double> L(ni, ni);
    L.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(L);
    if (ldlt.info() != Eigen::Success) throw Error("internal: the panel depth system is singular");
    options.deadline.check("embedding: harmonic solve");
    z = ldlt.solve(rhs);
  }
  return z;
}

// Stitch: one mesh vertex per point of M, triangles oriented by sheet parity; the interior
// depths `z` (bump in column max_sheets) give the interior points' depths.
void stitch_panels(const PanelComplex& pc, const PanelMesh& pm, const embedding::ClusterDepths& cd,
                   const Eigen::MatrixXd& z, int max_sheets, const EmbeddingOptions& options,
                   Embedding& out) {
  // Bump scale per face: sqrt(max u) ~ the face's inradius.
  std::vector<double> umax(pc.faces.size(), 0.0);
  for (const Site& s : pm.sites)
    if (s.interior >= 0) umax[s.face] = std::max(umax[s.face], z(s.interior, max_sheets));

  std::unordered_map<uint64_t, int> vertex_of;
  auto mesh_vertex = [&](const CornerRef& r, int panel, int sheet, int face) {
    const MPoint m = resolve(pc, pm, cd.z, r, panel, sheet);
    const uint64_t key = (static_cast<uint64_t>(r.site) << 32) | static_cast<uint32_t>(m.id);
    auto [it, fresh] = vertex_of.try_emplace(key, static_cast<int>(out.mesh.vertices.size()));
    if (!fresh) return it->second;
    const Site& s = pm.sites[r.site];
    double depth = m.depth;
    if (m.kind == MPoint::Kind::Interior) {
      const int n = pc.faces[face].sheets;
      const double bump = umax[face] > 0 ? z(s.interior, max_sheets) / std::sqrt(umax[face]) : 0.0;
      depth = z(s.interior, sheet) + options.panel_bump * (0.5 * (n - 1) - sheet) * bump;
    }
    out.mesh.vertices.push_back({s.position.x, s.position.y, depth});
    out.vertex_site.push_back(r.site);
    out.vertex_panel.push_back(m.kind == MPoint::Kind::Interior ? panel : -1);
    out.vertex_cluster.push_back(m.kind == MPoint::Kind::Cluster ? m.id : -1);
    out.vertex_edge.push_back(m.kind == MPoint::Kind::EdgePoint ? pc.sheet_edges[m.id].edge : -1);
    out.vertex_on_fold.push_back(m.kind == MPoint::Kind::Cluster ? pc.clusters[m.id].fold
                                 : m.kind == MPoint::Kind::EdgePoint
                                     ? pc.sheet_edges[m.id].kind == SheetEdge::Kind::Fold
                                     : false);
    return it->second;
  };
  std::vector<std::vector<int>> face_triangles(pc.faces.size());
  for (size_t t = 0; t < pm.triangles.size(); ++t)
    face_triangles[pm.triangle_face[t]].push_back(static_cast<int>(t));
  vertex_of.reserve(4 * pm.sites.size());
  for (size_t p = 0; p < pc.panels.size(); ++p) {
    const Panel& panel = pc.panels[p];
    options.deadline.check("embedding: stitching the panels");
    for (int t : face_triangles[panel.face]) {
      Tri tri;
      for (int j = 0; j < 3; ++j)
        tri[j] = mesh_vertex(pm.triangles[t][j], static_cast<int>(p), panel.sheet, panel.face);
      if (panel.sheet % 2) std::swap(tri[1], tri[2]);  // odd sheets face away from the viewer
      out.mesh.faces.push_back(tri);
      out.face_panel.push_back(static_cast<int>(p));
    }
  }
}
}  // namespace

Embedding embed(const PanelComplex& pc, const EmbeddingOptions& options) {
  if (!(options.max_triangle_edge > 0)) throw Error("the maximum triangle edge must be positive");
  Embedding out;
  const embedding::ClusterDepths cd = embedding::relax_cluster_depths(pc, options);
  out.cluster_depth = cd.z;
  out.spring_iterations = cd.iterations;
  out.spring_converged = cd.converged;
  out.stacks_resorted = cd.stacks_resorted;
  options.deadline.check("embedding: mass-spring relaxation");
  const PanelMesh pm = embedding::build_panel_mesh(
      pc, options.max_triangle_edge, options.triangle_shape_bound, options.contour_tolerance);
  options.deadline.check("embedding: constrained Delaunay mesh of the faces");

  int max_sheets = 0;
  for (const PlanarFace& f : pc.faces) max_sheets = std::max(max_sheets, f.sheets);
  const Eigen::MatrixXd z =
      harmonic_depths(harmonic_system(pc, pm, cd, max_sheets, options), pm.interior_sites, options);
  options.deadline.check("embedding: harmonic solve");
  stitch_panels(pc, pm, cd, z, max_sheets, options, out);
  out.panels = pc.panels;
  out.euler_characteristic = pc.euler_characteristic;
  out.components = pc.components;
  out.genus = pc.genus;
  return out;
}

}  // namespace smoothsketch
