// Taubin's lambda/mu smoothing (1995) on an Eigen sparse umbrella Laplacian.
#include <Eigen/SparseCore>

#include "surface/surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// Row-stochastic neighbour-average operator W (folds balanced); the Laplacian is W - I.
Eigen::SparseMatrix<double> average_operator(const TriMesh& mesh, const MoveMask& mask) {
  const NeighbourAverage a = neighbour_average(mesh, edge_table(mesh), mask);
  const int n = static_cast<int>(mesh.vertices.size());
  std::vector<Eigen::Triplet<double>> trips;
  trips.reserve(a.neighbour.size());
  for (int v = 0; v < n; ++v)
    for (int k = a.start[v]; k < a.start[v + 1]; ++k) trips.emplace_back(v, a.neighbour[k], a.weight[k]);
  Eigen::SparseMatrix<double> W(n, n);
  W.setFromTriplets(trips.begin(), trips.end());
  return W;
}
}  // namespace

void taubin_smooth(TriMesh& mesh, const MoveMask& mask, int iterations, double lambda, double mu) {
  const int n = static_cast<int>(mesh.vertices.size());
  if (n == 0 || iterations <= 0) return;
  const Eigen::SparseMatrix<double> W = average_operator(mesh, mask);
  Eigen::MatrixXd X(n, 3);
  for (int v = 0; v < n; ++v)
    for (int c = 0; c < 3; ++c) X(v, c) = mesh.vertices[v][c];
  Eigen::MatrixXd F(n, 3);  // 1 where the coordinate may move
  for (int v = 0; v < n; ++v)
    for (int c = 0; c < 3; ++c) F(v, c) = mask.free.empty() || mask.free[v][c] ? 1.0 : 0.0;
  for (int it = 0; it < iterations; ++it) {
    for (double step : {lambda, mu}) {
      const Eigen::MatrixXd delta = W * X - X;
      X += step * delta.cwiseProduct(F);
    }
  }
  for (int v = 0; v < n; ++v)
    for (int c = 0; c < 3; ++c) mesh.vertices[v][c] = X(v, c);
}

}  // namespace smoothsketch::surface
