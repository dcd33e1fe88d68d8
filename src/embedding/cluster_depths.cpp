#include "embedding/cluster_depths.hpp"

#include <algorithm>
#include <cmath>

namespace smoothsketch::embedding {

namespace {
struct Spring { int a, b; };  // ordering: a in front of b; inter-stack: a ~ b
}  // namespace

ClusterDepths relax_cluster_depths(const PanelComplex& pc, const EmbeddingOptions& o) {
  const int n = static_cast<int>(pc.clusters.size());
  std::vector<std::vector<int>> stacks(pc.vertices.size());
  for (int c = 0; c < n; ++c) stacks[pc.clusters[c].vertex].push_back(c);
  std::vector<Spring> order, link;
  ClusterDepths r;
  r.z.assign(n, 0.0);
  for (auto& s : stacks) {
    std::sort(s.begin(), s.end(), [&](int a, int b) { return pc.clusters[a].depth_rank < pc.clusters[b].depth_rank; });
    for (size_t t = 0; t < s.size(); ++t) {
      r.z[s[t]] = 0.5 * (static_cast<double>(s.size()) - 1) - static_cast<double>(t);
      if (t + 1 < s.size()) order.push_back({s[t], s[t + 1]});
    }
  }
  for (const SheetEdge& se : pc.sheet_edges)
    if (se.from_cluster != se.to_cluster) link.push_back({se.from_cluster, se.to_cluster});

  const double C = o.ordering_spring, k = o.inter_stack_spring;
  auto energy = [&](const std::vector<double>& z) {
    double e = 0;
    for (const Spring& s : order) {
      const double d = z[s.a] - z[s.b];
      if (d < 1) e += C * (std::exp(1 - d) - 1);
    }
    for (const Spring& s : link) e += 0.5 * k * (z[s.a] - z[s.b]) * (z[s.a] - z[s.b]);
    return e;
  };
  std::vector<double> force(n), trial(n);
  double e = energy(r.z), step = 0.01;
  for (r.iterations = 0; r.iterations < o.spring_max_iterations; ++r.iterations) {
    std::fill(force.begin(), force.end(), 0.0);
    for (const Spring& s : order) {
      const double d = r.z[s.a] - r.z[s.b];
      if (d < 1) {
        const double f = C * std::exp(1 - d);
        force[s.a] += f;
        force[s.b] -= f;
      }
    }
    for (const Spring& s : link) {
      const double f = k * (r.z[s.a] - r.z[s.b]);
      force[s.a] -= f;
      force[s.b] += f;
    }
    double fmax = 0;
    for (double f : force) fmax = std::max(fmax, std::abs(f));
    if (fmax == 0) { r.converged = true; break; }
    // Backtracking: shrink the step until the energy does not rise.
    double et = 0;
    for (;;) {
      for (int c = 0; c < n; ++c) trial[c] = r.z[c] + step * force[c];
      et = energy(trial);
      if (et <= e || step * fmax < o.spring_tolerance) break;
      step *= 0.5;
    }
    const double moved = step * fmax;
    if (et <= e) { r.z.swap(trial); e = et; }
    if (moved < o.spring_tolerance) { r.converged = true; break; }
    step *= 1.5;
  }
  double mean = 0;
  for (double z : r.z) mean += z;
  if (n > 0) mean /= n;
  for (double& z : r.z) z -= mean;
  // Strict order check (and repair) per stack.
  const double gap = 0.05;
  for (const auto& s : stacks) {
    bool ok = true;
    for (size_t t = 0; t + 1 < s.size(); ++t) ok = ok && r.z[s[t]] - r.z[s[t + 1]] >= gap;
    if (ok) continue;
    ++r.stacks_resorted;
    std::vector<double> zs;
    for (int c : s) zs.push_back(r.z[c]);
    std::sort(zs.rbegin(), zs.rend());
    for (size_t t = 0; t < s.size(); ++t) r.z[s[t]] = t == 0 ? zs[0] : std::min(zs[t], r.z[s[t - 1]] - gap);
  }
  return r;
}

}  // namespace smoothsketch::embedding
