// Depth order taken from the topological embedding itself, for drawings where the smooth
// order solve cannot satisfy every stack (cusps, T-junctions, pleats).
//
// The embedding (paper 5.1) is a topological embedding: at every site its vertices are in the
// right front-to-back order. So base = scale * z_embedding is a valid depth order, and the
// inflation term u = k sigma sqrt(h) is added scaled by a per-vertex factor alpha in [0, 1],
// lowered only where it would break that order. alpha = 0 everywhere is always valid, so the
// loop cannot fail; in practice alpha stays 1 on most of the surface and bodies stay round.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "surface/surface_steps.hpp"

namespace smoothsketch::surface {

LiftResult lift_by_embedding_order(const Embedding& e, const EdgeTable& t, const LiftResult& lift,
                                   double base_scale, double gap, int max_rounds) {
  const TriMesh& m = e.mesh;
  const int nv = static_cast<int>(m.vertices.size());
  std::vector<double> base(nv), alpha(nv, 1.0);
  for (int v = 0; v < nv; ++v) base[v] = base_scale * m.vertices[v][2];
  const std::vector<double>& u = lift.height;

  // Consecutive vertices of each site's stack, front (larger embedding z) first.
  struct Order {
    int front, back;
    double gap;
  };
  std::vector<Order> orders;
  {
    std::unordered_map<int, std::vector<int>> by_site;
    for (int v = 0; v < nv; ++v)
      if (static_cast<size_t>(v) < e.vertex_site.size() && e.vertex_site[v] >= 0) by_site[e.vertex_site[v]].push_back(v);
    for (auto& [site, vs] : by_site) {
      if (vs.size() < 2) continue;
      std::sort(vs.begin(), vs.end(), [&](int a, int b) { return base[a] > base[b]; });
      for (size_t i = 0; i + 1 < vs.size(); ++i) {
        const double sep = base[vs[i]] - base[vs[i + 1]];
        if (sep <= 0) continue;  // the embedding put them together: nothing to keep apart
        orders.push_back({vs[i], vs[i + 1], std::min(gap, 0.5 * sep)});
      }
    }
  }
  std::vector<std::vector<int>> nbr(nv);
  for (const auto& ed : t.edges) nbr[ed[0]].push_back(ed[1]), nbr[ed[1]].push_back(ed[0]);
  auto z = [&](int v) { return base[v] + alpha[v] * u[v]; };

  LiftResult r = lift;
  r.rounds = 0;
  bool clean = false;
  for (; r.rounds < max_rounds && !clean; ++r.rounds) {
    clean = true;
    for (const Order& c : orders) {
      if (z(c.back) + c.gap <= z(c.front)) continue;
      clean = false;
      // Scale both inflation terms by the factor that just restores the order.
      const double d = alpha[c.back] * u[c.back] - alpha[c.front] * u[c.front];
      const double room = base[c.front] - base[c.back] - c.gap;  // >= 0 by the gap choice
      const double s = d > 0 ? std::clamp(room / d, 0.0, 1.0) * 0.95 : 0.0;
      alpha[c.front] *= s;
      alpha[c.back] *= s;
    }
    if (clean) break;
    // Spread each reduction smoothly to the neighbours (only ever lowering alpha), so the
    // flattened spot blends into the round surface instead of forming a pit.
    for (int pass = 0; pass < 3; ++pass) {
      std::vector<double> next = alpha;
      for (int v = 0; v < nv; ++v) {
        if (nbr[v].empty()) continue;
        double mean = 0;
        for (int w : nbr[v]) mean += alpha[w];
        mean /= static_cast<double>(nbr[v].size());
        next[v] = std::min(alpha[v], 0.5 * (alpha[v] + mean));
      }
      alpha.swap(next);
    }
  }
  if (!clean) {  // last resort, still an embedding: the plain (scaled) embedding depths
    for (const Order& c : orders)
      if (z(c.back) + c.gap > z(c.front)) alpha[c.front] = alpha[c.back] = 0;
    bool ok = true;
    for (const Order& c : orders) ok = ok && z(c.back) < z(c.front);
    if (!ok) std::fill(alpha.begin(), alpha.end(), 0.0);
  }
  double worst = 0;
  for (const Order& c : orders) worst = std::max(worst, z(c.back) - z(c.front));
  r.max_order_violation = std::max(0.0, worst);
  r.mesh = m;
  r.height.assign(nv, 0.0);
  r.base = base;
  for (int v = 0; v < nv; ++v) {
    r.height[v] = alpha[v] * u[v];
    r.mesh.vertices[v][2] = base[v] + r.height[v];
  }
  return r;
}

}  // namespace smoothsketch::surface
