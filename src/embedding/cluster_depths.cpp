// SPDX-License-Identifier: GPL-3.0-or-later
#include "cluster_depths.hpp"

#include <algorithm>
#include <cmath>

namespace smoothsketch::embedding {

namespace {
// The bracket width at which the bisection of a gap's equilibrium stops: gaps are O(1), so this
// is far below any depth that matters and still well above their rounding.
constexpr double kBisectionWidth = 1e-13;

struct Stacks {
  std::vector<std::vector<int>> stacks;  // per planar vertex: its clusters, front to back
  std::vector<int> rank, stack_of;       // per cluster: its place in its stack, and the stack
};

// The clusters stacked over each planar vertex in depth order, starting 1 apart.
Stacks stack_clusters(const PanelComplex& pc, ClusterDepths& r) {
  const int n = static_cast<int>(pc.clusters.size());
  const int ns = static_cast<int>(pc.vertices.size());
  std::vector<std::vector<int>> stacks(ns);
  for (int c = 0; c < n; ++c) stacks[pc.clusters[c].vertex].push_back(c);
  std::vector<int> rank(n), stack_of(n);
  r.z.assign(n, 0.0);
  for (int s = 0; s < ns; ++s) {
    auto& st = stacks[s];
    std::sort(st.begin(), st.end(),
              [&](int a, int b) { return pc.clusters[a].depth_rank < pc.clusters[b].depth_rank; });
    for (size_t t = 0; t < st.size(); ++t) {
      rank[st[t]] = static_cast<int>(t);
      stack_of[st[t]] = s;
      r.z[st[t]] =
          0.5 * (static_cast<double>(st.size()) - 1) - static_cast<double>(t);  // gaps of 1
    }
  }
  return {std::move(stacks), std::move(rank), std::move(stack_of)};
}

struct Link {
  int a, b;
};

// The inter-stack springs: one per M-edge between distinct clusters, listed under each stack
// it touches.
struct Links {
  std::vector<Link> links;
  std::vector<std::vector<int>> stack_links;
};

Links inter_stack_links(const PanelComplex& pc, const std::vector<int>& stack_of) {
  const int ns = static_cast<int>(pc.vertices.size());
  std::vector<Link> links;
  std::vector<std::vector<int>> stack_links(ns);
  for (const SheetEdge& se : pc.sheet_edges) {
    if (se.from_cluster == se.to_cluster) continue;
    const int id = static_cast<int>(links.size());
    links.push_back({se.from_cluster, se.to_cluster});
    stack_links[stack_of[se.from_cluster]].push_back(id);
    if (stack_of[se.to_cluster] != stack_of[se.from_cluster])
      stack_links[stack_of[se.to_cluster]].push_back(id);
  }
  return {std::move(links), std::move(stack_links)};
}

// Minimizes A/2 x^2 + B x + U(x) over x, U the ordering energy with spring C (with_u) or 0.
double solve_1d(double A, double B, double current, bool with_u, double C) {
  if (A <= 0) return with_u ? std::max(current, 1.0) : current;
  const double free = -B / A;
  if (!with_u || free >= 1) return free;
  // A x + B - C e^(1-x) = 0 on x < 1: increasing in x; bracket and bisect.
  double lo = std::min(free, 1.0) - 1, hi = 1;
  while (A * lo + B - C * std::exp(1 - lo) > 0) lo -= 1;
  for (int it = 0; it < 100 && hi - lo > kBisectionWidth; ++it) {
    const double mid = 0.5 * (lo + hi);
    (A * mid + B - C * std::exp(1 - mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// One coordinate-descent sweep over stack s's coordinates; the largest move it made.
double sweep_stack(int s, const Stacks& sk, const Links& lk, const EmbeddingOptions& options,
                   ClusterDepths& r) {
  const auto& [stacks, rank, stack_of] = sk;
  const auto& [links, stack_links] = lk;
  const double C = options.ordering_spring, k = options.inter_stack_spring;
  double moved = 0;
  const auto& st = stacks[s];
  // Coordinate q = -1: the base (every cluster of the stack); q >= 0: the gap after rank q
  // (clusters of rank > q move by minus its change).
  for (int q = -1; q + 1 < static_cast<int>(st.size()); ++q) {
    // (Through sk, not the bindings: clang 14 cannot capture a structured binding.)
    auto moves = [&sk, s, q](int c) {
      return sk.stack_of[c] == s && sk.rank[c] > q ? (q < 0 ? 1.0 : -1.0) : 0.0;
    };
    double A = 0, B = 0;  // d/dx of the springs: A (x - x0) + B at x0
    for (int id : stack_links[s]) {
      const double sl = moves(links[id].a) - moves(links[id].b);
      if (sl == 0) continue;
      A += k * sl * sl;
      B += k * sl * (r.z[links[id].a] - r.z[links[id].b]);
    }
    const double x0 = q < 0 ? r.z[st[0]] : r.z[st[q]] - r.z[st[q + 1]];
    const double x = solve_1d(A, B - A * x0, x0, q >= 0, C);
    const double delta = x - x0;
    if (delta == 0) continue;
    moved = std::max(moved, std::abs(delta));
    for (size_t t = (q < 0 ? 0 : q + 1); t < st.size(); ++t) r.z[st[t]] += q < 0 ? delta : -delta;
  }
  return moved;
}

// Strict order check (and repair) per stack.
void resort_stacks(const std::vector<std::vector<int>>& stacks, ClusterDepths& r) {
  const double gap = 0.05;
  for (const auto& st : stacks) {
    bool ok = true;
    for (size_t t = 0; t + 1 < st.size(); ++t) ok = ok && r.z[st[t]] - r.z[st[t + 1]] >= gap;
    if (ok) continue;
    ++r.stacks_resorted;
    std::vector<double> zs;
    for (int c : st) zs.push_back(r.z[c]);
    std::sort(zs.rbegin(), zs.rend());
    for (size_t t = 0; t < st.size(); ++t)
      r.z[st[t]] = t == 0 ? zs[0] : std::min(zs[t], r.z[st[t - 1]] - gap);
  }
}
}  // namespace

// The paper's force law F(d) = C e^(1-d) (d < 1), 0 otherwise, is the derivative of the convex
// energy U(d) = C (e^(1-d) - 1) for d < 1, 0 otherwise; the inter-stack springs add
// k/2 (z_a - z_b)^2. The equilibrium of the paper's system is the minimum of their sum. U has a
// kink at d = 1 (the force jumps from C to 0), where plain gradient steps stall, so the sum is
// minimized by exact coordinate descent in coordinates that separate the kinks: per stack its
// front depth ("base") and the gaps d between consecutive clusters. Each one-dimensional problem
// is convex and solved exactly; for a smooth convex term plus a separable convex one this
// converges to the minimum (Tseng 2001).
ClusterDepths relax_cluster_depths(const PanelComplex& pc, const EmbeddingOptions& options) {
  const int n = static_cast<int>(pc.clusters.size());
  const int ns = static_cast<int>(pc.vertices.size());
  ClusterDepths r;
  const Stacks sk = stack_clusters(pc, r);
  const Links lk = inter_stack_links(pc, sk.stack_of);
  for (r.iterations = 0; r.iterations < options.spring_max_iterations; ++r.iterations) {
    options.deadline.poll("embedding: mass-spring relaxation",
                          16);  // a sweep is linear in the springs
    double moved = 0;
    for (int s = 0; s < ns; ++s) moved = std::max(moved, sweep_stack(s, sk, lk, options, r));
    if (moved < options.spring_tolerance) {
      r.converged = true;
      ++r.iterations;
      break;
    }
  }
  double mean = 0;
  for (double z : r.z) mean += z;
  if (n > 0) mean /= n;
  for (double& z : r.z) z -= mean;
  resort_stacks(sk.stacks, r);
  return r;
}

}  // namespace smoothsketch::embedding
