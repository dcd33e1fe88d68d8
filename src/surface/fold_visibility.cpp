// Which fold vertices carry the drawn contour and which a guessed, hidden one.
#include <algorithm>

#include "smoothsketch/tolerances.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

MoveMask folds_z_only(const std::vector<bool>& on_fold, const std::vector<bool>& hidden) {
  MoveMask m = MoveMask::all(on_fold.size());
  for (size_t v = 0; v < on_fold.size(); ++v)
    if (on_fold[v] && !(v < hidden.size() && hidden[v])) m.free[v] = {false, false, true};
  m.fold = on_fold;
  return m;
}

std::vector<bool> hidden_fold_vertices(const Embedding& e, const EdgeTable& t, const Patches& pt,
                                       const TriMesh& lifted, const TriMesh& remeshed,
                                       const std::vector<bool>& remeshed_on_fold) {
  // A fold of M is visible where nothing lies in front of it: the front one of its two
  // panels is the front-most sheet of their face.
  std::vector<std::array<int, 2>> hidden_edges, visible_edges;
  for (size_t i = 0; i < t.edges.size(); ++i) {
    if (!pt.edge_is_fold[i]) continue;
    const auto [f, g] = t.edge_faces[i];
    const int s = std::min(e.panels[e.face_panel[f]].sheet, e.panels[e.face_panel[g]].sheet);
    (s > 0 ? hidden_edges : visible_edges).push_back(t.edges[i]);
  }
  std::vector<bool> hidden(remeshed.vertices.size(), false);
  if (hidden_edges.empty()) return hidden;
  auto dist = [&](const Vec3& p, const std::array<int, 2>& ed) {
    const Vec3 &a = lifted.vertices[ed[0]], &b = lifted.vertices[ed[1]];
    const Vec3 u = sub(b, a), w = sub(p, a);
    const double s = std::clamp(dot(w, u) / std::max(dot(u, u), kNonZero), 0.0, 1.0);
    return norm(sub(w, Vec3{u[0] * s, u[1] * s, u[2] * s}));
  };
  auto nearest = [&](const Vec3& p, const std::vector<std::array<int, 2>>& edges) {
    double d = 1e300;
    for (const auto& ed : edges) d = std::min(d, dist(p, ed));
    return d;
  };
  // Remeshed fold vertices lie on the embedding's fold edges (lifted: hidden and visible
  // folds are apart in depth where they overlap in the plane).
  for (size_t v = 0; v < remeshed.vertices.size(); ++v)
    if (remeshed_on_fold[v])
      hidden[v] = nearest(remeshed.vertices[v], hidden_edges) <
                  nearest(remeshed.vertices[v], visible_edges);
  return hidden;
}

}  // namespace smoothsketch::surface
