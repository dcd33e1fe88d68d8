// Graded planar refinement next to the folds (see surface_steps.hpp).
#include <cmath>
#include <unordered_map>

#include "surface/surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// Splits every edge of the marked faces (and so the faces around them, conformingly).
Embedding refine_once(const Embedding& e, const EdgeTable& t, const Patches& pt, const std::vector<bool>& marked) {
  std::vector<bool> split(t.edges.size(), false);
  for (size_t f = 0; f < e.mesh.faces.size(); ++f)
    if (marked[f])
      for (int k = 0; k < 3; ++k) split[t.face_edges[f][k]] = true;
  // An edge is split in every sheet once it is split in one: all sheets over a planar face
  // keep one triangulation, so vertex-wise depth order keeps their triangles apart.
  auto site_pair = [&](size_t i) {
    const long long sa = e.vertex_site[t.edges[i][0]], sb = e.vertex_site[t.edges[i][1]];
    return std::min(sa, sb) * (1LL << 32) + std::max(sa, sb);
  };
  {
    std::unordered_map<long long, bool> by_sites;
    for (size_t i = 0; i < t.edges.size(); ++i)
      if (split[i]) by_sites[site_pair(i)] = true;
    for (size_t i = 0; i < t.edges.size(); ++i)
      if (!split[i] && by_sites.count(site_pair(i))) split[i] = true;
  }
  Embedding r = e;
  r.mesh.faces.clear();
  r.face_panel.clear();
  r.vertex_on_fold = pt.vertex_on_fold;
  int next_site = 0;
  for (int s : e.vertex_site) next_site = std::max(next_site, s + 1);
  std::vector<int> mid(t.edges.size(), -1);
  std::unordered_map<long long, int> mid_site;
  for (size_t i = 0; i < t.edges.size(); ++i) {
    if (!split[i]) continue;
    const auto [a, b] = t.edges[i];
    const Vec3 &p = e.mesh.vertices[a], &q = e.mesh.vertices[b];
    mid[i] = static_cast<int>(r.mesh.vertices.size());
    r.mesh.vertices.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
    // Midpoints over the same two sites share a site: the sheets above each other stay ordered.
    const long long sa = e.vertex_site[a], sb = e.vertex_site[b];
    const auto [it, inserted] = mid_site.emplace(std::min(sa, sb) * (1LL << 32) + std::max(sa, sb), next_site);
    if (inserted) ++next_site;
    r.vertex_site.push_back(it->second);
    r.vertex_panel.push_back(e.vertex_panel[a] >= 0 ? e.vertex_panel[a] : e.vertex_panel[b]);
    r.vertex_cluster.push_back(-1);
    r.vertex_edge.push_back(pt.edge_is_fold[i] ? e.vertex_edge[a] : -1);
    r.vertex_on_fold.push_back(pt.edge_is_fold[i]);
  }
  for (size_t f = 0; f < e.mesh.faces.size(); ++f) {
    const Tri& c = e.mesh.faces[f];
    const int panel = e.face_panel[f];
    // m[k] = midpoint of edge (c[k], c[k+1]) or -1.
    const int m[3] = {mid[t.face_edges[f][0]], mid[t.face_edges[f][1]], mid[t.face_edges[f][2]]};
    const int n = (m[0] >= 0) + (m[1] >= 0) + (m[2] >= 0);
    auto add = [&](int a, int b, int d) { r.mesh.faces.push_back({a, b, d}), r.face_panel.push_back(panel); };
    if (n == 0) {
      add(c[0], c[1], c[2]);
    } else if (n == 3) {
      add(c[0], m[0], m[2]), add(m[0], c[1], m[1]), add(m[2], m[1], c[2]), add(m[0], m[1], m[2]);
    } else if (n == 1) {
      const int k = m[0] >= 0 ? 0 : m[1] >= 0 ? 1 : 2;  // edge (c[k], c[k+1]) split
      add(c[k], m[k], c[(k + 2) % 3]), add(m[k], c[(k + 1) % 3], c[(k + 2) % 3]);
    } else {
      const int k = m[0] < 0 ? 0 : m[1] < 0 ? 1 : 2;  // edge (c[k], c[k+1]) kept
      const int a = c[k], b = c[(k + 1) % 3], d = c[(k + 2) % 3];
      const int mb = m[(k + 1) % 3], md = m[(k + 2) % 3];  // on (b, d) and (d, a)
      // The quad's diagonal is chosen by site, so every sheet splits it the same way.
      add(md, mb, d);
      if (e.vertex_site[a] < e.vertex_site[b]) add(a, b, mb), add(a, mb, md);
      else add(a, b, md), add(b, mb, md);
    }
  }
  return r;
}
}  // namespace

Embedding refine_folds(const Embedding& e, int levels) {
  Embedding r = e;
  for (int i = 0; i < levels; ++i) {
    const EdgeTable t = edge_table(r.mesh);
    const Patches pt = fold_patches(r, t);
    std::vector<bool> marked(r.mesh.faces.size(), false);
    for (size_t f = 0; f < r.mesh.faces.size(); ++f)
      for (int v : r.mesh.faces[f]) marked[f] = marked[f] || pt.vertex_on_fold[v];
    r = refine_once(r, t, pt, marked);
  }
  return r;
}

Embedding refine_by_bending(const Embedding& e, double inflation, double max_dihedral_deg, int max_rounds, int* rounds) {
  Embedding r = e;
  const double cos_max = std::cos(max_dihedral_deg * M_PI / 180.0);
  int round = 0;
  for (; round < max_rounds; ++round) {
    const EdgeTable t = edge_table(r.mesh);
    const Patches pt = fold_patches(r, t);
    LiftOptions lo;
    lo.inflation = inflation;
    lo.inflation_only = true;
    const TriMesh z = lift_embedding(r, t, pt, lo).mesh;
    std::vector<std::array<double, 3>> n(z.faces.size());
    for (size_t f = 0; f < z.faces.size(); ++f) {
      const Vec3 &a = z.vertices[z.faces[f][0]], &b = z.vertices[z.faces[f][1]], &c = z.vertices[z.faces[f][2]];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      std::array<double, 3> x{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      const double l = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      if (l > 0) x = {x[0] / l, x[1] / l, x[2] / l};
      n[f] = x;
    }
    std::vector<bool> marked(z.faces.size(), false);
    bool any = false;
    for (size_t i = 0; i < t.edges.size(); ++i) {
      const auto [f, g] = t.edge_faces[i];
      if (g < 0) continue;
      const double c = n[f][0] * n[g][0] + n[f][1] * n[g][1] + n[f][2] * n[g][2];
      if (c < cos_max) marked[f] = marked[g] = any = true;
    }
    if (!any) break;
    r = refine_once(r, t, pt, marked);
  }
  if (rounds) *rounds = round;
  return r;
}

}  // namespace smoothsketch::surface
