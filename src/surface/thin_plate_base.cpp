// SPDX-License-Identifier: GPL-3.0-or-later
// Thin-plate base under order constraints: where a front sheet lies over another body, the
// base rises over it smoothly (C1), where the membrane relaxation (umbrella steps with
// push-apart) left a crease along the border of the contact region.
//
// The energy's matrix factors as (L + beta M) M^-1 (L + beta M) (bending, a membrane term
// 2 beta L and the pull beta^2 M), so one Cholesky factorization of a Laplacian-sized matrix
// serves every round; the few held pairs enter through their Schur complement (a small dense
// system), exactly rather than by a penalty.
#include "thin_plate_base.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "laplacian_triplets.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/tolerances.hpp"

namespace smoothsketch::surface {

namespace {
using SpMat = Eigen::SparseMatrix<double>;
using Trip = Eigen::Triplet<double>;

// A vertex's mass is at least this fraction of the mean: only sliver triangles' is raised.
constexpr double kMinMassFraction = 1e-3;

struct Weights {
  std::vector<double> w;  // planar cotangent weight per edge
  Eigen::VectorXd mass;   // lumped planar area per vertex, slivers' raised
};

Weights thin_plate_weights(const TriMesh& m, const EdgeTable& t) {
  const int nv = static_cast<int>(m.vertices.size());
  PlanarWeights pw = planar_weights(m, t);
  std::vector<double> w = std::move(pw.w);
  Eigen::VectorXd mass = Eigen::Map<const Eigen::VectorXd>(pw.mass.data(), nv);
  const double mean_mass = std::max(mass.sum() / std::max(nv, 1), kNonZero);
  for (int v = 0; v < nv; ++v) mass[v] = std::max(mass[v], kMinMassFraction * mean_mass);
  return {std::move(w), std::move(mass)};
}

// L + beta M.
SpMat membrane_matrix(const EdgeTable& t, const Weights& wm, double beta) {
  const int nv = static_cast<int>(wm.mass.size());
  const std::vector<double>& w = wm.w;
  SpMat S(nv, nv);
  std::vector<Trip> lt;
  lt.reserve(4 * t.edges.size() + nv);
  append_laplacian(t, w, lt);
  for (int v = 0; v < nv; ++v) lt.emplace_back(v, v, beta * wm.mass[v]);
  S.setFromTriplets(lt.begin(), lt.end());
  return S;
}

// The worst violations first: holding one lifts its surroundings smoothly, which usually
// clears the milder ones nearby (each held pair costs two solves).
void add_violated(const std::vector<PairBound>& bounds, const Eigen::VectorXd& b,
                  double add_fraction, std::vector<int>& to, std::vector<char>& in) {
  auto diff = [&](const PairBound& c) { return b[c.front] - b[c.back]; };
  double worst = 0;
  for (size_t i = 0; i < bounds.size(); ++i)
    if (!in[i]) worst = std::max(worst, bounds[i].min_diff - diff(bounds[i]));
  const double cut = add_fraction * worst;
  for (size_t i = 0; i < bounds.size(); ++i) {
    const double short_by = bounds[i].min_diff - diff(bounds[i]);
    if (!in[i] && short_by > 0 && short_by >= cut) {
      to.push_back(static_cast<int>(i));
      in[i] = 1;
    }
  }
}

// The base holding every pair of `held` at its bound (plus the margin) through their Schur
// complement; returns the pairs' multipliers.
template <class Response>
Eigen::VectorXd hold_pairs(const std::vector<PairBound>& bounds, const std::vector<int>& held,
                           const Eigen::VectorXd& unheld, double margin, Response&& resp,
                           Eigen::VectorXd& b) {
  const int k = static_cast<int>(held.size());
  std::vector<const Eigen::VectorXd*> gp(k);
  for (int j = 0; j < k; ++j) gp[j] = &resp(held[j]);
  auto g = [&](int j) -> const Eigen::VectorXd& { return *gp[j]; };
  Eigen::MatrixXd K(k, k);
  Eigen::VectorXd rhs(k);
  for (int i = 0; i < k; ++i) {
    const PairBound& c = bounds[held[i]];
    rhs[i] = c.min_diff + margin - (unheld[c.front] - unheld[c.back]);
    for (int j = 0; j < k; ++j) K(i, j) = g(j)[c.front] - g(j)[c.back];
  }
  const Eigen::VectorXd lambda = K.ldlt().solve(rhs);
  b = unheld;
  for (int j = 0; j < k; ++j) b += lambda[j] * g(j);
  return lambda;
}
}  // namespace

std::vector<double> thin_plate_base(const TriMesh& m, const EdgeTable& t,
                                    const std::vector<double>& b0,
                                    const std::vector<PairBound>& bounds,
                                    const ThinPlateBaseOptions& o, ThinPlateBaseStats* stats) {
  const int nv = static_cast<int>(m.vertices.size());
  const Weights wm = thin_plate_weights(m, t);
  const Eigen::VectorXd& mass = wm.mass;
  const double beta = 1.0 / (o.pull_length * o.pull_length);
  const SpMat S = membrane_matrix(t, wm, beta);
  Eigen::SimplicialLDLT<SpMat> solver(S);
  if (solver.info() != Eigen::Success)
    throw Error("surface: the thin-plate base system failed to factorize");
  // A^-1 x with A = S M^-1 S.
  auto apply_inverse = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd y = solver.solve(x);
    return solver.solve(mass.cwiseProduct(y));
  };
  const Eigen::Map<const Eigen::VectorXd> start(b0.data(), nv);
  const Eigen::VectorXd unheld = apply_inverse(beta * beta * mass.cwiseProduct(start));

  // A held pair i moves the base by lambda_i g_i, g_i = A^-1 (e_front - e_back): computed
  // once per pair.
  std::unordered_map<int, Eigen::VectorXd> response;
  auto resp = [&](int i) -> const Eigen::VectorXd& {
    auto it = response.find(i);
    if (it == response.end()) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(nv);
      e[bounds[i].front] = 1;
      e[bounds[i].back] = -1;
      it = response.emplace(i, apply_inverse(e)).first;
    }
    return it->second;
  };

  ThinPlateBaseStats st;
  Eigen::VectorXd b = unheld;
  std::vector<int> held;  // indices into bounds
  std::vector<char> is_held(bounds.size(), 0);
  add_violated(bounds, b, o.add_fraction, held, is_held);
  for (st.rounds = 0; st.rounds < o.max_rounds && !held.empty();) {
    if (static_cast<int>(response.size()) > o.max_columns) break;
    ++st.rounds;
    const Eigen::VectorXd lambda = hold_pairs(bounds, held, unheld, o.margin, resp, b);
    // Primal-dual active set: keep a held pair while it pushes (lambda > 0), hold every pair
    // the new base leaves short of its bound.
    std::vector<int> next;
    for (int j = 0; j < static_cast<int>(held.size()); ++j)
      if (lambda[j] > 0) next.push_back(held[j]);
    std::vector<char> in_next(bounds.size(), 0);
    for (int i : next) in_next[i] = 1;
    add_violated(bounds, b, o.add_fraction, next, in_next);
    const bool same = in_next == is_held;
    held.swap(next);
    is_held.swap(in_next);
    if (same) break;
  }
  st.active = static_cast<int>(held.size());
  std::vector<double> out(b.data(), b.data() + nv);
  st.worst_violation = 0;
  for (const PairBound& c : bounds)
    st.worst_violation = std::max(st.worst_violation, c.min_diff - (out[c.front] - out[c.back]));
  if (stats) *stats = st;
  return out;
}

}  // namespace smoothsketch::surface
