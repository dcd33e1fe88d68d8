// SPDX-License-Identifier: GPL-3.0-or-later
// Vertex fans and the embedded-star certificate (see vertex_stars.hpp).
#include "vertex_stars.hpp"

#include <algorithm>
#include <cmath>

namespace smoothsketch::eval {

namespace {
double norm1(const Vec3& a) { return std::abs(a[0]) + std::abs(a[1]) + std::abs(a[2]); }

// Scratch space for one star (sized for the highest valence), kept across vertices.
struct Scratch {
  std::vector<int> succ;
  std::vector<Vec3> da, c;
  std::vector<double> len, y;
};

// The closed fan around p = pos[v] projects one-to-one (see the header) along n, the sum of its
// faces' normals. Face k is (v, next[k], next[succ[k]]). Let L be the map x -> (e1.x, e2.x)
// with the computed e1, e2 (e1 x e2 along n within a few ulp). The exact image of face k,
// (0, L a, L b) with a, b its corners less p, has orientation (e1 x e2).(a x b); the computed
// n.c[k] is within ~20 ulp of |n| |a| |b| of it (scaled alike), far inside the margin. The
// winding count uses the computed y = e2.a: replacing the exact y's by them moves each
// projected point by a few ulp of |a|, which keeps every face's orientation positive, so neither
// the ring's winding around 0 nor the count (valid for a ring turning counter-clockwise by less
// than half a turn at each step) changes.
bool star_certified(const std::vector<Vec3>& pos, int v, const int* next, const int* succ,
                    int valence, Scratch& s) {
  constexpr double kMargin = 1e-10;
  const auto m = static_cast<size_t>(valence);
  if (m < 3) return false;
  Vec3* d =
      s.da.data();  // ring vertex next[k] less p (face k's second corner; its third is d[succ[k]])
  Vec3* c = s.c.data();
  double* len = s.len.data();
  double* y = s.y.data();
  const Vec3& p = pos[v];
  for (size_t k = 0; k < m; ++k) {
    d[k] = sub(pos[next[k]], p);
    len[k] = norm1(d[k]);
  }
  Vec3 n{0, 0, 0};
  for (size_t k = 0; k < m; ++k) {
    c[k] = cross(d[k], d[succ[k]]);
    n[0] += c[k][0];
    n[1] += c[k][1];
    n[2] += c[k][2];
  }
  // No normalising: the tests below only need signs, and n's length for the margin.
  const double nn = norm(n);
  if (!(nn > 0) || !std::isfinite(nn)) return false;
  bool positive = true;
  for (size_t k = 0; k < m; ++k) positive &= dot(n, c[k]) > kMargin * nn * len[k] * len[succ[k]];
  if (!positive) return false;
  // Any e1 across n (n x the axis n is least along: at least 0.8 |n| long), e2 = n x e1.
  const int axis = std::abs(n[0]) <= std::abs(n[1]) && std::abs(n[0]) <= std::abs(n[2]) ? 0
                   : std::abs(n[1]) <= std::abs(n[2])                                   ? 1
                                                                                        : 2;
  Vec3 t{0, 0, 0};
  t[axis] = 1;
  const Vec3 e2 = cross(n, cross(n, t));
  // Every step turns counter-clockwise by less than half a turn, so the ring winds once around
  // 0 exactly when one step goes from below the e1 axis to on or above it.
  int winding = 0;
  for (size_t k = 0; k < m; ++k) y[k] = dot(e2, d[k]);
  for (size_t k = 0; k < m; ++k) winding += (y[k] < 0) & (y[succ[k]] >= 0);
  return winding == 1;
}

enum class Fan { None, Open, Closed };

// Whether the m corners of a vertex (corner k is the face (v, next[k], prev[k])) form one fan,
// each corner followed by the one whose `next` is its `prev`: None when they do not (a
// repeated directed edge, a non-manifold vertex). The scans are branch-free: the matches are
// where the data says, which a predictor cannot guess.
Fan fan_of(const int* next, const int* prev, int m, int* succ) {
  bool repeated = false;  // each edge out of v once (so each edge into v once, too)
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) repeated |= next[i] == next[j];
  if (repeated) return Fan::None;
  bool open = false;
  for (int i = 0; i < m; ++i) {
    int r = -1;
    for (int j = m - 1; j >= 0; --j) r = next[j] == prev[i] ? j : r;
    succ[i] = r;
    open |= r < 0;
  }
  if (!open) {  // a permutation: one cycle?
    int n = 1, i = succ[0];
    for (; i != 0 && n < m; i = succ[i]) ++n;
    return i == 0 && n == m ? Fan::Closed : Fan::None;
  }
  // Open: one path from the corner nothing precedes through all the others.
  int start = -1;
  for (int j = 0; j < m; ++j) {
    bool preceded = false;
    for (int k = 0; k < m; ++k) preceded |= succ[k] == j;
    if (!preceded) {
      if (start >= 0) return Fan::None;
      start = j;
    }
  }
  int n = 0, i = start;
  for (; i >= 0 && n < m; i = succ[i]) ++n;
  return start >= 0 && n == m && i < 0 ? Fan::Open : Fan::None;
}
}  // namespace

VertexStars vertex_stars(const TriMesh& mesh) {
  VertexStars s;
  const size_t nv = mesh.vertices.size(), nf = mesh.faces.size();
  s.first.assign(nv + 1, 0);
  for (const Tri& f : mesh.faces) {
    for (int k : f)
      if (k < 0 || static_cast<size_t>(k) >= nv) return VertexStars{};
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) return VertexStars{};
    ++s.first[f[0] + 1];
    ++s.first[f[1] + 1];
    ++s.first[f[2] + 1];
  }
  for (size_t v = 0; v < nv; ++v) s.first[v + 1] += s.first[v];
  // Corners grouped by vertex: the face, and the next and previous corners of the face.
  struct Corner {
    int next, prev;
  };
  std::vector<Corner> corner(3 * nf);
  s.face.resize(3 * nf);
  {
    std::vector<int> at(s.first.begin(), s.first.end() - 1);
    for (size_t f = 0; f < nf; ++f) {
      const Tri& t = mesh.faces[f];
      const int c0 = at[t[0]]++, c1 = at[t[1]]++, c2 = at[t[2]]++;
      corner[c0] = {t[1], t[2]};
      corner[c1] = {t[2], t[0]};
      corner[c2] = {t[0], t[1]};
      s.face[c0] = s.face[c1] = s.face[c2] = static_cast<int>(f);
    }
  }
  s.certified.assign(nv, 0);
  Scratch scratch;
  int valence = 0;
  for (size_t v = 0; v < nv; ++v) valence = std::max(valence, s.first[v + 1] - s.first[v]);
  scratch.succ.resize(valence);
  scratch.da.resize(valence);
  scratch.c.resize(valence);
  scratch.len.resize(valence);
  scratch.y.resize(valence);
  std::vector<int> next(valence), prev(valence);
  for (size_t v = 0; v < nv; ++v) {
    const int b = s.first[v], m = s.first[v + 1] - b;
    if (m == 0) continue;
    for (int k = 0; k < m; ++k) {
      next[k] = corner[b + k].next;
      prev[k] = corner[b + k].prev;
    }
    const Fan fan = fan_of(next.data(), prev.data(), m, scratch.succ.data());
    if (fan == Fan::None) return VertexStars{};
    // At a boundary: not certified.
    if (fan == Fan::Closed)
      s.certified[v] = star_certified(mesh.vertices, static_cast<int>(v), next.data(),
                                      scratch.succ.data(), m, scratch);
  }
  s.manifold = true;
  return s;
}

}  // namespace smoothsketch::eval
