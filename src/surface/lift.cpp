// SPDX-License-Identifier: GPL-3.0-or-later
// Lifting the embedding: x, y stay on their sites, z = base + k sigma sqrt(h).
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "laplacian_triplets.hpp"
#include "smoothsketch/error.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
using SpMat = Eigen::SparseMatrix<double>;
using Trip = Eigen::Triplet<double>;

// A vertex's lumped area is at least this (normalized frame), so the mass matrix stays
// invertible at a vertex whose faces all have zero area.
constexpr double kMinMass = 1e-12;
// The weak anchor of the base at 0 (times the mass matrix) next to its thin-plate energy:
// without it the energy leaves a constant base free.
constexpr double kAnchorWeight = 1e-3;
// A target's (and a fold pair's shared base's) penalty, relative to the largest diagonal
// entry of the smoothing system: stiff enough to hold like a constraint.
constexpr double kPenaltyStiffness = 1e4;
// An order pair out of order by at most this (normalized frame) counts as in order: the
// rounds stop there, and a vertex short of its need by no more is not pinned.
constexpr double kOrderSlack = 1e-4;
// The need and target of a vertex that no order pair lifts: below any height.
constexpr double kNoTarget = -1e300;

struct PanelInfo {
  int face = -1, sheet = 0;
};

// The planar face and sheet of embedding face f's panel (none: face -1, sheet 0).
PanelInfo panel_of(const Embedding& e, int f) {
  PanelInfo p;
  if (static_cast<size_t>(f) < e.face_panel.size() && e.face_panel[f] >= 0 &&
      static_cast<size_t>(e.face_panel[f]) < e.panels.size()) {
    p.face = e.panels[e.face_panel[f]].face;
    p.sheet = e.panels[e.face_panel[f]].sheet;
  }
  return p;
}

// planar_weights with every vertex's mass kept off zero.
PlanarWeights clamped_planar_weights(const TriMesh& m, const EdgeTable& t) {
  PlanarWeights pw = planar_weights(m, t);
  for (double& x : pw.mass) x = std::max(x, kMinMass);
  return pw;
}

using FoldSigns = std::unordered_map<long long, std::pair<double, int>>;  // patch * nv + vertex

// Sign of the inflation at each fold vertex, per patch: +1 where the patch is the front
// sheet of the fold (lower sheet index), -1 where it is the back one.
FoldSigns fold_signs(const Embedding& e, const EdgeTable& t, const Patches& pt, int nv) {
  FoldSigns fold_sign;
  for (size_t i = 0; i < t.edges.size(); ++i) {
    if (!pt.edge_is_fold[i]) continue;
    const auto [f, g] = t.edge_faces[i];
    const double sf = panel_of(e, f).sheet < panel_of(e, g).sheet ? 1.0 : -1.0;
    for (int v : t.edges[i]) {
      auto& a = fold_sign[static_cast<long long>(pt.face_patch[f]) * nv + v];
      a.first += sf;
      a.second++;
      auto& b = fold_sign[static_cast<long long>(pt.face_patch[g]) * nv + v];
      b.first -= sf;
      b.second++;
    }
  }
  return fold_sign;
}

// h and sigma at the unknowns, the vertices off the folds (idx: vertex -> unknown, or -1).
struct Inflation {
  std::vector<int> idx;
  Eigen::VectorXd h, sigma;
};

Inflation solve_inflation(const EdgeTable& t, const Patches& pt, const PlanarWeights& pw,
                          const FoldSigns& fold_sign, int nv) {
  const auto& [w, mass] = pw;
  // Unknowns: vertices off the folds (each lies in exactly one patch).
  std::vector<int> idx(nv, -1);
  int ni = 0;
  for (int v = 0; v < nv; ++v)
    if (!pt.vertex_on_fold[v]) idx[v] = ni++;
  std::vector<Trip> trips;
  Eigen::VectorXd rhs_h = Eigen::VectorXd::Zero(ni), rhs_s = Eigen::VectorXd::Zero(ni);
  for (int v = 0; v < nv; ++v)
    if (idx[v] >= 0) rhs_h[idx[v]] = mass[v];
  for (size_t i = 0; i < t.edges.size(); ++i) {
    const auto [a, b] = t.edges[i];
    const int patch = pt.face_patch[t.edge_faces[i][0]];
    for (int s = 0; s < 2; ++s) {
      const int p = s ? b : a, q = s ? a : b;
      if (idx[p] < 0) continue;
      trips.emplace_back(idx[p], idx[p], w[i]);
      if (idx[q] >= 0) {
        trips.emplace_back(idx[p], idx[q], -w[i]);
      } else {
        auto it = fold_sign.find(static_cast<long long>(patch) * nv + q);
        const double sigma_b = it == fold_sign.end() ? 0.0 : it->second.first / it->second.second;
        rhs_s[idx[p]] += w[i] * sigma_b;
      }
    }
  }
  Eigen::VectorXd h = Eigen::VectorXd::Zero(ni), sigma = Eigen::VectorXd::Zero(ni);
  if (ni > 0) {
    SpMat A(ni, ni);
    A.setFromTriplets(trips.begin(), trips.end());
    Eigen::SimplicialLDLT<SpMat> solver(A);
    if (solver.info() != Eigen::Success)
      throw Error("surface: the Poisson system is singular (a patch without folds?)");
    h = solver.solve(rhs_h);
    sigma = solver.solve(rhs_s);
  }
  return {std::move(idx), std::move(h), std::move(sigma)};
}

// Sigma at each face corner on a fold, from the fold signs of the face's patch (else 0).
std::vector<std::array<double, 3>> fold_corner_sigma(const TriMesh& m, const Patches& pt,
                                                     const FoldSigns& fold_sign) {
  const int nv = static_cast<int>(m.vertices.size());
  const int nf = static_cast<int>(m.faces.size());
  std::vector<std::array<double, 3>> corner_sigma(nf, {0.0, 0.0, 0.0});
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int v = m.faces[f][i];
      if (!pt.vertex_on_fold[v]) continue;
      auto it = fold_sign.find(static_cast<long long>(pt.face_patch[f]) * nv + v);
      if (it != fold_sign.end()) corner_sigma[f][i] = it->second.first / it->second.second;
    }
  return corner_sigma;
}

// (planar face, lower sheet) of each fold.
std::map<std::pair<int, int>, bool> fold_pairs(const Embedding& e, const EdgeTable& t,
                                               const Patches& pt) {
  std::map<std::pair<int, int>, bool> fold_pair;
  for (size_t i = 0; i < t.edges.size(); ++i)
    if (pt.edge_is_fold[i]) {
      const PanelInfo a = panel_of(e, t.edge_faces[i][0]), b = panel_of(e, t.edge_faces[i][1]);
      fold_pair[{a.face, std::min(a.sheet, b.sheet)}] = true;
    }
  return fold_pair;
}

// Per vertex: planar face -> the lowest sheet of the vertex there.
std::vector<std::map<int, int>> lowest_sheets(const Embedding& e) {
  const TriMesh& m = e.mesh;
  std::vector<std::map<int, int>> vsheet(m.vertices.size());
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
    const PanelInfo p = panel_of(e, f);
    for (int v : m.faces[f]) {
      auto [it, ins] = vsheet[v].emplace(p.face, p.sheet);
      if (!ins) it->second = std::min(it->second, p.sheet);
    }
  }
  return vsheet;
}

struct Order {
  int front, back;
  double gap;
};

// Stack order constraints: at one site, within one planar face, consecutive sheets.
std::vector<Order> stack_orders(const Embedding& e, const EdgeTable& t, const Patches& pt,
                                const std::vector<double>& u, const LiftOptions& o) {
  const TriMesh& m = e.mesh;
  const int nv = static_cast<int>(m.vertices.size());
  const std::map<std::pair<int, int>, bool> fold_pair = fold_pairs(e, t, pt);
  const std::vector<std::map<int, int>> vsheet = lowest_sheets(e);
  std::vector<Order> orders;
  std::unordered_map<int, std::vector<int>> by_site;
  for (int v = 0; v < nv; ++v) {
    const int s = static_cast<size_t>(v) < e.vertex_site.size() ? e.vertex_site[v] : -1;
    if (s >= 0) by_site[s].push_back(v);
  }
  for (auto& [site, vs] : by_site) {
    if (vs.size() < 2) continue;
    // Over a planar vertex (cusp, crossing, T) one face meets the stack at several corners,
    // so face sheets do not order it: take the embedding's own depth order there.
    bool cluster_site = false;
    for (int v : vs)
      cluster_site = cluster_site ||
                     (static_cast<size_t>(v) < e.vertex_cluster.size() && e.vertex_cluster[v] >= 0);
    if (cluster_site) {
      std::vector<int> byz = vs;
      std::sort(byz.begin(), byz.end(),
                [&](int a, int b) { return m.vertices[a][2] > m.vertices[b][2]; });
      for (size_t i = 0; i + 1 < byz.size(); ++i)
        orders.push_back({byz[i], byz[i + 1], 0.1 * o.gap});
      continue;
    }
    std::map<int, std::vector<std::pair<int, int>>> per_face;  // face -> (sheet, vertex)
    for (int v : vs)
      for (auto [face, sh] : vsheet[v]) per_face[face].push_back({sh, v});
    for (auto& [face, list] : per_face) {
      std::sort(list.begin(), list.end());
      for (size_t i = 0; i + 1 < list.size(); ++i) {
        if (list[i].second == list[i + 1].second || list[i].first == list[i + 1].first) continue;
        const bool partners =
            list[i + 1].first == list[i].first + 1 && fold_pair.count({face, list[i].first});
        // Sheets that are both close to their folds may be close to each other, but never
        // closer than a tenth of the gap.
        const int f = list[i].second, b = list[i + 1].second;
        const double g =
            std::max(0.1 * o.gap, std::min(o.gap, 0.5 * (std::abs(u[f]) + std::abs(u[b]))));
        orders.push_back({f, b, partners ? 0.0 : g});
      }
    }
  }
  return orders;
}

// Two vertices that are fold partners in one face (e.g. either side of a contour edge) are
// partners everywhere: no gap between them elsewhere either, or the order would conflict
// with their shared base.
void share_partner_gaps(std::vector<Order>& orders) {
  std::map<std::pair<int, int>, bool> partner;
  for (const Order& c : orders)
    if (c.gap == 0.0) partner[{c.front, c.back}] = true;
  for (Order& c : orders)
    if (partner.count({c.front, c.back})) c.gap = 0.0;
}

// The base's system: thin-plate smooth (L M^-1 L), anchored weakly at 0, fold partners tied
// together with the penalty rho, which also pulls active vertices to their targets.
void build_base_system(const EdgeTable& t, const PlanarWeights& pw,
                       const std::vector<Order>& orders, int nv, SpMat& Q, double& rho) {
  const auto& [w, mass] = pw;
  std::vector<Trip> lt;
  append_laplacian(t, w, lt);
  SpMat L(nv, nv), Minv(nv, nv), M(nv, nv);
  L.setFromTriplets(lt.begin(), lt.end());
  {
    std::vector<Trip> mi, mm;
    for (int v = 0; v < nv; ++v) {
      mi.emplace_back(v, v, 1.0 / mass[v]);
      mm.emplace_back(v, v, mass[v]);
    }
    Minv.setFromTriplets(mi.begin(), mi.end());
    M.setFromTriplets(mm.begin(), mm.end());
  }
  Q = SpMat(L * Minv * L) + kAnchorWeight * M;
  double qmax = 0;
  for (int v = 0; v < nv; ++v) qmax = std::max(qmax, Q.coeff(v, v));
  rho = kPenaltyStiffness * qmax;
  // The two sheets of one fold share their base at every site: base is the body's mid-surface,
  // so a body pushed forward moves as a whole instead of being squashed.
  {
    std::vector<Trip> ct;
    for (const Order& c : orders)
      if (c.gap == 0.0) {
        ct.emplace_back(c.front, c.front, rho);
        ct.emplace_back(c.back, c.back, rho);
        ct.emplace_back(c.front, c.back, -rho);
        ct.emplace_back(c.back, c.front, -rho);
      }
    SpMat C(nv, nv);
    C.setFromTriplets(ct.begin(), ct.end());
    Q += C;
  }
}

// No body needs to sit further forward than a full stack of the thickest bodies: a cap
// that stops runaway pushing when the order constraints are inconsistent (a cycle).
double stack_cap(const Embedding& e, const std::vector<double>& u, double gap) {
  const int nv = static_cast<int>(u.size());
  double umax = 0;
  int max_sheets = 1;
  for (int v = 0; v < nv; ++v) umax = std::max(umax, std::abs(u[v]));
  for (const Panel& p : e.panels) max_sheets = std::max(max_sheets, p.sheet + 1);
  return max_sheets * (2 * umax + gap);
}

// base: with the front vertex of every violated pair pulled up to its target; rounds until no
// pair is out of order (r.rounds, r.max_order_violation). The system is built only when a
// round needs it (a drawing without stacks is in order at base = 0).
Eigen::VectorXd ordered_base(const EdgeTable& t, const PlanarWeights& pw,
                             const std::vector<Order>& orders, const std::vector<double>& u,
                             double cap, const LiftOptions& o, LiftResult& r) {
  const int nv = static_cast<int>(u.size());
  SpMat Q;
  double rho = 0;
  Eigen::VectorXd base = Eigen::VectorXd::Zero(nv);
  std::vector<double> target(nv, kNoTarget);
  std::vector<bool> active(nv, false);
  Eigen::SimplicialLDLT<SpMat> solver;
  bool analyzed = false;
  auto zof = [&](int v) { return base[v] + u[v]; };
  for (r.rounds = 0; r.rounds <= o.max_rounds; ++r.rounds) {
    double worst = 0;
    std::vector<double> need(nv, kNoTarget);
    for (const Order& c : orders) {
      const double viol = zof(c.back) + c.gap - zof(c.front);
      worst = std::max(worst, viol);
      need[c.front] = std::max(need[c.front], zof(c.back) + c.gap - u[c.front]);
    }
    r.max_order_violation = worst;
    if (worst <= kOrderSlack || r.rounds == o.max_rounds) break;
    // First rounds activate only the worst violations: lifting them lifts their surroundings
    // smoothly, and a pushed-forward body then clears its neighbours without being pinned
    // to them (pinning everywhere copies the obstacle's kinks into the base); later rounds
    // take every violation, so the loop ends.
    double worst_need = 0;
    for (int v = 0; v < nv; ++v) worst_need = std::max(worst_need, need[v] - base[v]);
    for (int v = 0; v < nv; ++v) {
      if (need[v] > base[v] + std::max(kOrderSlack, (r.rounds < 5 ? 0.9 : 0.0) * worst_need))
        active[v] = true;
      if (active[v]) target[v] = std::min(cap, std::max(target[v], need[v] + 0.1 * o.gap));
    }
    if (Q.rows() == 0) build_base_system(t, pw, orders, nv, Q, rho);
    SpMat A = Q;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nv);
    for (int v = 0; v < nv; ++v)
      if (active[v]) {
        A.coeffRef(v, v) += rho;
        rhs[v] = rho * target[v];
      }
    if (!analyzed) {
      solver.analyzePattern(A);
      analyzed = true;
    }
    solver.factorize(A);
    if (solver.info() != Eigen::Success)
      throw Error("surface: the depth-order system failed to factorize");
    base = solver.solve(rhs);
    // An inequality, not an equality: release vertices the penalty pulls down (their
    // multiplier has the wrong sign), so the base can rise smoothly above its obstacle.
    for (int v = 0; v < nv; ++v)
      if (active[v] && base[v] > target[v]) {
        active[v] = false;
        target[v] = kNoTarget;
      }
  }
  return base;
}
}  // namespace

LiftResult lift_embedding(const Embedding& e, const EdgeTable& t, const Patches& pt,
                          const LiftOptions& o) {
  const TriMesh& m = e.mesh;
  const int nv = static_cast<int>(m.vertices.size());
  const PlanarWeights pw = clamped_planar_weights(m, t);
  const FoldSigns fold_sign = fold_signs(e, t, pt, nv);
  const auto [idx, h, sigma] = solve_inflation(t, pt, pw, fold_sign, nv);
  std::vector<std::array<double, 3>> corner_sigma = fold_corner_sigma(m, pt, fold_sign);
  const double k = 2.0 * o.inflation;
  std::vector<double> u(nv, 0.0);  // signed inflation height
  for (int v = 0; v < nv; ++v)
    if (idx[v] >= 0)
      u[v] = k * std::clamp(sigma[idx[v]], -1.0, 1.0) * std::sqrt(std::max(h[idx[v]], 0.0));

  if (o.inflation_only) {  // z = the inflation term alone (cheap: for refinement decisions)
    LiftResult q;
    q.mesh = m;
    for (int v = 0; v < nv; ++v) q.mesh.vertices[v][2] = u[v];
    q.height = u;
    q.fold_sigma = corner_sigma;
    q.h.assign(nv, 0.0);
    q.sigma.assign(nv, 0.0);
    q.base.assign(nv, 0.0);
    for (int v = 0; v < nv; ++v)
      if (idx[v] >= 0) {
        q.h[v] = std::max(h[idx[v]], 0.0);
        q.sigma[v] = std::clamp(sigma[idx[v]], -1.0, 1.0);
      }
    return q;
  }

  std::vector<Order> orders = stack_orders(e, t, pt, u, o);
  share_partner_gaps(orders);
  const double cap = stack_cap(e, u, o.gap);

  LiftResult r;
  r.mesh = m;
  const Eigen::VectorXd base = ordered_base(t, pw, orders, u, cap, o, r);
  for (int v = 0; v < nv; ++v) r.mesh.vertices[v][2] = base[v] + u[v];
  r.height = u;
  r.fold_sigma = std::move(corner_sigma);
  r.h.assign(nv, 0.0);
  r.sigma.assign(nv, 0.0);
  r.base.assign(nv, 0.0);
  for (int v = 0; v < nv; ++v) {
    r.base[v] = base[v];
    if (idx[v] >= 0) {
      r.h[v] = std::max(h[idx[v]], 0.0);
      r.sigma[v] = std::clamp(sigma[idx[v]], -1.0, 1.0);
    }
  }
  return r;
}

}  // namespace smoothsketch::surface
