// SPDX-License-Identifier: GPL-3.0-or-later
// Taubin 2001 ("Linear anisotropic mesh filtering"): filter the face normal field with
// lambda/mu, then move vertices so faces become orthogonal to the filtered normals (least
// squares, solved by a few Jacobi-style gradient sweeps).
#include <Eigen/Geometry>
#include <Eigen/SparseCore>
#include <cmath>

#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
Eigen::Vector3d P(const Vec3& a) { return {a[0], a[1], a[2]}; }
}  // namespace

void anisotropic_smooth(TriMesh& mesh, const MoveMask& mask, int iterations) {
  const EdgeTable t = edge_table(mesh);
  const int nf = static_cast<int>(mesh.faces.size()), nv = static_cast<int>(mesh.vertices.size());
  if (nf == 0) return;
  // Face adjacency operator (faces sharing an edge), row-stochastic.
  std::vector<Eigen::Triplet<double>> trips;
  std::vector<int> deg(nf, 0);
  for (const auto& ef : t.edge_faces)
    if (ef[1] >= 0) {
      deg[ef[0]]++;
      deg[ef[1]]++;
    }
  for (const auto& ef : t.edge_faces)
    if (ef[1] >= 0) {
      trips.emplace_back(ef[0], ef[1], 1.0 / deg[ef[0]]);
      trips.emplace_back(ef[1], ef[0], 1.0 / deg[ef[1]]);
    }
  Eigen::SparseMatrix<double> W(nf, nf);
  W.setFromTriplets(trips.begin(), trips.end());
  std::vector<int> vdeg(nv, 0);
  for (const Tri& f : mesh.faces)
    for (int v : f) vdeg[v]++;

  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd N(nf, 3);
    for (int f = 0; f < nf; ++f) {
      const Tri& tr = mesh.faces[f];
      Eigen::Vector3d n = (P(mesh.vertices[tr[1]]) - P(mesh.vertices[tr[0]]))
                              .cross(P(mesh.vertices[tr[2]]) - P(mesh.vertices[tr[0]]));
      const double l = n.norm();
      N.row(f) = l > 0 ? Eigen::RowVector3d((n / l).transpose()) : Eigen::RowVector3d::Zero();
    }
    for (int k = 0; k < 5; ++k)
      for (double step : {0.5, -0.53}) N += step * (W * N - N);
    for (int f = 0; f < nf; ++f) {
      const double l = N.row(f).norm();
      if (l > 0) N.row(f) /= l;
    }
    // Least-squares fit: each face pulls its edges orthogonal to its filtered normal.
    for (int sweep = 0; sweep < 5; ++sweep) {
      std::vector<Eigen::Vector3d> d(nv, Eigen::Vector3d::Zero());
      for (int f = 0; f < nf; ++f) {
        const Tri& tr = mesh.faces[f];
        const Eigen::Vector3d n = N.row(f).transpose();
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            if (a != b) d[tr[a]] += n * n.dot(P(mesh.vertices[tr[b]]) - P(mesh.vertices[tr[a]]));
      }
      for (int v = 0; v < nv; ++v) {
        if (vdeg[v] == 0) continue;
        for (int c = 0; c < 3; ++c)
          if (mask.free.empty() || mask.free[v][c])
            mesh.vertices[v][c] += 0.5 * d[v][c] / (2.0 * vdeg[v]);
      }
    }
  }
}

}  // namespace smoothsketch::surface
