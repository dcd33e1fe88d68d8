// SPDX-License-Identifier: GPL-3.0-or-later
// Taubin's lambda/mu smoothing (1995) on an Eigen sparse umbrella Laplacian.
#include <Eigen/SparseCore>

#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// The Laplacian W - I of the row-stochastic neighbour average W (folds balanced), row-major:
// with positions as an n x 3 row-major block, each step is one pass over the rows.
using RowSparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
RowSparse laplacian(const TriMesh& mesh, const NeighbourAverage& a) {
  const int n = static_cast<int>(mesh.vertices.size());
  std::vector<Eigen::Triplet<double>> trips;
  trips.reserve(a.neighbour.size() + n);
  for (int v = 0; v < n; ++v) {
    if (a.start[v + 1] > a.start[v]) trips.emplace_back(v, v, -1.0);
    for (int k = a.start[v]; k < a.start[v + 1]; ++k)
      trips.emplace_back(v, a.neighbour[k], a.weight[k]);
  }
  RowSparse L(n, n);
  L.setFromTriplets(trips.begin(), trips.end());
  return L;
}
}  // namespace

void taubin_smooth(TriMesh& mesh, const MoveMask& mask, int iterations, double lambda, double mu) {
  if (mesh.vertices.empty() || iterations <= 0) return;
  taubin_smooth(mesh, mask, neighbour_average(mesh, edge_table(mesh), mask), iterations, lambda,
                mu);
}

void taubin_smooth(TriMesh& mesh, const MoveMask& mask, const NeighbourAverage& avg, int iterations,
                   double lambda, double mu) {
  const int n = static_cast<int>(mesh.vertices.size());
  if (n == 0 || iterations <= 0) return;
  const RowSparse L = laplacian(mesh, avg);
  Positions X(n, 3), D(n, 3);
  for (int v = 0; v < n; ++v)
    for (int c = 0; c < 3; ++c) X(v, c) = mesh.vertices[v][c];
  Positions F(n, 3);  // 1 where the coordinate may move
  for (int v = 0; v < n; ++v)
    for (int c = 0; c < 3; ++c) F(v, c) = mask.free.empty() || mask.free[v][c] ? 1.0 : 0.0;
  for (int it = 0; it < iterations; ++it) {
    for (double step : {lambda, mu}) {
      D.noalias() = L * X;
      X += step * D.cwiseProduct(F);
    }
  }
  for (int v = 0; v < n; ++v)
    for (int c = 0; c < 3; ++c) mesh.vertices[v][c] = X(v, c);
}

}  // namespace smoothsketch::surface
