// Vertex fans and the embedded-star certificate (see vertex_stars.hpp).
#include "eval/vertex_stars.hpp"

#include <algorithm>
#include <cmath>

namespace smoothsketch::eval {

namespace {
double norm1(const Vec3& a) { return std::abs(a[0]) + std::abs(a[1]) + std::abs(a[2]); }

// Scratch space for one star (sized for the highest valence), kept across vertices.
struct Scratch {
  std::vector<int> order;
  std::vector<Vec3> d, c;
  std::vector<double> len;
};

// The closed fan around p = pos[v] with ring vertices ring[order[k]] in order projects one-to-one
// (see the header), along n, the sum of its faces' normals. Let L be the map x -> (e1.x, e2.x)
// with the computed e1, e2 (e1 x e2 ~ n). The exact image of face k, (0, L d[k-1], L d[k]), has
// orientation (e1 x e2).(d[k-1] x d[k]); the computed n.c[k] is within ~20 ulp of |d[k-1]| |d[k]|
// of it, far inside the margin. The winding count uses the computed y = e2.d: replacing the exact
// y's by them moves each projected point by a few ulp of |d|, which keeps every face's
// orientation positive, so neither the winding of the ring around 0 nor the count (valid for a
// ring turning counter-clockwise by less than half a turn at each step) changes.
bool star_certified(const std::vector<Vec3>& pos, int v, const int* ring, int valence, Scratch& s) {
  constexpr double kMargin = 1e-10;
  const auto m = static_cast<size_t>(valence);
  if (m < 3) return false;
  Vec3* d = s.d.data();
  Vec3* c = s.c.data();
  double* len = s.len.data();
  const Vec3& p = pos[v];
  for (size_t k = 0; k < m; ++k) d[k] = sub(pos[ring[s.order[k]]], p), len[k] = norm1(d[k]);
  Vec3 n{0, 0, 0};
  for (size_t k = 0, l = m - 1; k < m; l = k++) {
    c[k] = cross(d[l], d[k]);
    n[0] += c[k][0], n[1] += c[k][1], n[2] += c[k][2];
  }
  const double nn = norm(n);
  if (!(nn > 0) || !std::isfinite(nn)) return false;
  n = {n[0] / nn, n[1] / nn, n[2] / nn};
  for (size_t k = 0, l = m - 1; k < m; l = k++)
    if (!(dot(n, c[k]) > kMargin * len[l] * len[k])) return false;
  // Any unit e1 across n; take the axis n is least along.
  const int axis = std::abs(n[0]) <= std::abs(n[1]) && std::abs(n[0]) <= std::abs(n[2]) ? 0
                   : std::abs(n[1]) <= std::abs(n[2])                                 ? 1
                                                                                       : 2;
  Vec3 t{0, 0, 0};
  t[axis] = 1;
  Vec3 e1 = cross(n, t);
  const double l1 = norm(e1);
  e1 = {e1[0] / l1, e1[1] / l1, e1[2] / l1};
  const Vec3 e2 = cross(n, e1);
  // Every step turns counter-clockwise by less than half a turn, so the ring winds once around
  // 0 exactly when one step goes from below the e1 axis to on or above it.
  int winding = 0;
  double y0 = dot(e2, d[m - 1]);
  for (size_t k = 0; k < m; ++k) {
    const double y = dot(e2, d[k]);
    winding += y0 < 0 && y >= 0;
    y0 = y;
  }
  return winding == 1;
}

enum class Fan { None, Open, Closed };

// Orders the m corners of a vertex (corner k is the face (v, next[k], prev[k])) into one fan,
// writing their indices to order[0..m): each corner followed by the one whose `next` is its
// `prev`. None when they do not form one fan (a repeated directed edge, a non-manifold vertex).
// Branch-free scans: the matches are where the data says, which a predictor cannot guess.
Fan order_fan(const int* next, const int* prev, int m, int* order) {
  bool repeated = false;  // each edge out of v once (so each edge into v once, too)
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) repeated |= next[i] == next[j];
  if (repeated) return Fan::None;
  auto successor = [&](int i) {
    int r = -1;
    for (int j = m - 1; j >= 0; --j) r = next[j] == prev[i] ? j : r;
    return r;
  };
  int n = 0, i = 0;
  do order[n++] = i, i = successor(i);
  while (i > 0 && n < m);
  if (i == 0) return n == m ? Fan::Closed : Fan::None;
  // Open: start again from the corner nothing precedes (the only one, or not one fan).
  int start = -1;
  for (int j = 0; j < m; ++j) {
    bool preceded = false;
    for (int k = 0; k < m; ++k) preceded |= prev[k] == next[j];
    if (!preceded) {
      if (start >= 0) return Fan::None;
      start = j;
    }
  }
  if (start < 0) return Fan::None;
  n = 0;
  for (i = start; i >= 0 && n < m; i = successor(i)) order[n++] = i;
  return n == m && i < 0 ? Fan::Open : Fan::None;
}
}  // namespace

VertexStars vertex_stars(const TriMesh& mesh) {
  VertexStars s;
  const size_t nv = mesh.vertices.size(), nf = mesh.faces.size();
  for (const Tri& f : mesh.faces) {
    for (int k : f)
      if (k < 0 || static_cast<size_t>(k) >= nv) return s;
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) return s;
  }
  s.first.assign(nv + 1, 0);
  for (const Tri& f : mesh.faces)
    for (int k : f) ++s.first[k + 1];
  for (size_t v = 0; v < nv; ++v) s.first[v + 1] += s.first[v];
  // Corners grouped by vertex: face, next and previous corner of the face.
  std::vector<int> face(3 * nf), next(3 * nf), prev(3 * nf);
  {
    std::vector<int> at(s.first.begin(), s.first.end() - 1);
    for (size_t f = 0; f < nf; ++f) {
      const Tri& t = mesh.faces[f];
      for (int k = 0; k < 3; ++k) {
        const int c = at[t[k]]++;
        face[c] = static_cast<int>(f), next[c] = t[k == 2 ? 0 : k + 1], prev[c] = t[k == 0 ? 2 : k - 1];
      }
    }
  }
  s.face.resize(3 * nf);
  s.certified.assign(nv, 0);
  Scratch scratch;
  int valence = 0;
  for (size_t v = 0; v < nv; ++v) valence = std::max(valence, s.first[v + 1] - s.first[v]);
  scratch.order.resize(valence), scratch.d.resize(valence), scratch.c.resize(valence), scratch.len.resize(valence);
  for (size_t v = 0; v < nv; ++v) {
    const int b = s.first[v], m = s.first[v + 1] - b;
    if (m == 0) continue;
    const Fan fan = order_fan(&next[b], &prev[b], m, scratch.order.data());
    if (fan == Fan::None) return VertexStars{};
    for (int k = 0; k < m; ++k) s.face[b + k] = face[b + scratch.order[k]];
    // At a boundary: not certified.
    if (fan == Fan::Closed) s.certified[v] = star_certified(mesh.vertices, static_cast<int>(v), &next[b], m, scratch);
  }
  s.manifold = true;
  return s;
}

}  // namespace smoothsketch::eval
