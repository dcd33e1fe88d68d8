// Taubin's lambda/mu smoothing (1995) on an Eigen sparse umbrella Laplacian.
#include <Eigen/SparseCore>

#include "surface/surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// Row-stochastic neighbour-average operator W; the umbrella Laplacian is W - I.
Eigen::SparseMatrix<double> neighbour_average(const TriMesh& mesh) {
  const EdgeTable t = edge_table(mesh);
  const int n = static_cast<int>(mesh.vertices.size());
  std::vector<int> degree(n, 0);
  for (const auto& e : t.edges) degree[e[0]]++, degree[e[1]]++;
  std::vector<Eigen::Triplet<double>> trips;
  trips.reserve(t.edges.size() * 2);
  for (const auto& e : t.edges) {
    trips.emplace_back(e[0], e[1], 1.0 / degree[e[0]]);
    trips.emplace_back(e[1], e[0], 1.0 / degree[e[1]]);
  }
  Eigen::SparseMatrix<double> W(n, n);
  W.setFromTriplets(trips.begin(), trips.end());
  return W;
}
}  // namespace

void taubin_smooth(TriMesh& mesh, const MoveMask& mask, int iterations, double lambda, double mu) {
  const int n = static_cast<int>(mesh.vertices.size());
  if (n == 0 || iterations <= 0) return;
  const Eigen::SparseMatrix<double> W = neighbour_average(mesh);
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
