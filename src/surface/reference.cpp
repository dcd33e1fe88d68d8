// SPDX-License-Identifier: GPL-3.0-or-later
// A fold-refined copy of the lifted surface for the remesher to project onto.
#include <cmath>

#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
struct Corner {
  double x, y, h, sigma, base;
  bool fold;
};
Corner mid(const Corner& a, const Corner& b) {
  return {(a.x + b.x) / 2,         (a.y + b.y) / 2,       (a.h + b.h) / 2,
          (a.sigma + b.sigma) / 2, (a.base + b.base) / 2, a.fold && b.fold};
}
}  // namespace

Reference fold_refined_reference(const TriMesh& m, const LiftResult& l, const Patches& pt,
                                 double inflation, int levels) {
  const double k = 2.0 * inflation;
  std::vector<std::array<Corner, 3>> tris;
  std::vector<int> patch;
  for (size_t f = 0; f < m.faces.size(); ++f) {
    std::array<Corner, 3> c;
    double s = 0;
    int n = 0;
    for (int i = 0; i < 3; ++i) {
      const int v = m.faces[f][i];
      c[i] = {m.vertices[v][0], m.vertices[v][1], l.h[v],
              l.sigma[v],       l.base[v],        pt.vertex_on_fold[v]};
      if (!c[i].fold) {
        s += c[i].sigma;
        ++n;
      }
    }
    // A fold corner takes its face's sign (h = 0 there, so only the interpolation sees it).
    for (auto& x : c)
      if (x.fold) x.sigma = n ? s / n : 1.0;
    tris.push_back(c);
    patch.push_back(pt.face_patch[f]);
  }
  for (int level = 0; level < levels; ++level) {
    std::vector<std::array<Corner, 3>> next;
    std::vector<int> next_patch;
    for (size_t t = 0; t < tris.size(); ++t) {
      const auto& c = tris[t];
      if (!(c[0].fold || c[1].fold || c[2].fold)) {
        next.push_back(c);
        next_patch.push_back(patch[t]);
        continue;
      }
      const Corner a = mid(c[0], c[1]), b = mid(c[1], c[2]), d = mid(c[2], c[0]);
      for (const auto& q :
           {std::array<Corner, 3>{c[0], a, d}, {a, c[1], b}, {d, b, c[2]}, {a, b, d}}) {
        next.push_back(q);
        next_patch.push_back(patch[t]);
      }
    }
    tris.swap(next);
    patch.swap(next_patch);
  }
  Reference r;
  r.patch = patch;
  r.triangles.reserve(tris.size());
  for (const auto& c : tris) {
    std::array<Vec3, 3> t;
    for (int i = 0; i < 3; ++i)
      t[i] = {c[i].x, c[i].y, c[i].base + k * c[i].sigma * std::sqrt(std::max(c[i].h, 0.0))};
    r.triangles.push_back(t);
  }
  return r;
}

}  // namespace smoothsketch::surface
