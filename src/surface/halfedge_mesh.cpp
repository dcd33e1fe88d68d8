// SPDX-License-Identifier: GPL-3.0-or-later
// Implicit half-edge mesh: construction and the split / collapse / flip operations.
#include "halfedge_mesh.hpp"

#include <algorithm>

#include "smoothsketch/error.hpp"

namespace smoothsketch::surface {

HalfedgeMesh::HalfedgeMesh(const std::vector<Tri>& faces, int vertex_count,
                           const std::vector<char>& flags)
    : corner_(3 * faces.size()),
      opp_(3 * faces.size(), -1),
      flag_(flags),
      out_(vertex_count, -1),
      valence_(vertex_count, 0) {
  if (flag_.size() != opp_.size()) flag_.assign(opp_.size(), 0);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int i = 0; i < 3; ++i) corner_[3 * f + i] = faces[f][i];
  const int nh = static_cast<int>(opp_.size());
  for (int h = 0; h < nh; ++h) {
    const int a = origin(h), b = target(h);
    if (a < 0 || b < 0 || a >= vertex_count || b >= vertex_count || a == b)
      throw Error("remeshing: a face refers to a vertex that does not exist or repeats one");
  }
  // The half-edges leaving each vertex (CSR), sorted by target: a twin is found by binary
  // search among its target's few, duplicates sit next to each other.
  std::vector<int> start(vertex_count + 1, 0);
  for (int h = 0; h < nh; ++h) ++start[origin(h) + 1];
  for (int v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<int> fill(start.begin(), start.end() - 1);
  std::vector<std::pair<int, int>> leaving(nh);  // (target, half-edge)
  for (int h = 0; h < nh; ++h) leaving[fill[origin(h)]++] = {target(h), h};
  for (int v = 0; v < vertex_count; ++v)
    std::sort(leaving.begin() + start[v], leaving.begin() + start[v + 1]);
  for (int h = 0; h < nh; ++h) {
    const int a = origin(h), b = target(h);
    out_[a] = h;  // the last half-edge leaving a, as the rotations below expect nothing else
    const auto mine = std::equal_range(
        leaving.begin() + start[a], leaving.begin() + start[a + 1], std::pair{b, -1},
        [](const auto& x, const auto& y) { return x.first < y.first; });
    const auto twins = std::equal_range(
        leaving.begin() + start[b], leaving.begin() + start[b + 1], std::pair{a, -1},
        [](const auto& x, const auto& y) { return x.first < y.first; });
    const auto same = mine.second - mine.first, found = twins.second - twins.first;
    if (found > 1 || (same > 1 && found > 0))
      throw Error("remeshing needs a manifold mesh (an edge has more than two faces)");
    if (same > 1) throw Error("remeshing needs a manifold, consistently oriented mesh");
    if (found == 0) throw Error("remeshing needs a closed mesh (an edge has one face)");
    opp_[h] = twins.first->second;
  }
  for (int h = 0; h < nh; ++h) flag_[h] = static_cast<char>(flag_[h] || flag_[opp_[h]]);
  // One fan per vertex: turning round it from out_ meets every face it is a corner of.
  for (int v = 0; v < vertex_count; ++v) {
    if (out_[v] < 0) continue;
    valence_[v] = fan_size(v);
    if (valence_[v] != start[v + 1] - start[v])
      throw Error("remeshing needs a manifold mesh (vertex " + std::to_string(v) +
                  " joins two fans)");
  }
}

int HalfedgeMesh::fan_size(int v) const {
  int n = 0;
  const int h0 = out_[v];
  int h = h0;
  do {
    ++n;
    h = rotate(h);
  } while (h != h0 && n < 1 << 20);
  return n;
}

void HalfedgeMesh::ring(int v, std::vector<int>& out) const {
  out.clear();
  const int h0 = out_[v];
  int h = h0;
  do {
    out.push_back(target(h));
    h = rotate(h);
  } while (h != h0 && out.size() < (1u << 20));
}

int HalfedgeMesh::find_halfedge(int a, int b) const {
  const int h0 = out_[a];
  int h = h0, n = 0;
  do {
    if (target(h) == b) return h;
    h = rotate(h);
  } while (h != h0 && ++n < 1 << 20);
  return -1;
}

void HalfedgeMesh::set_face(int f, Tri v, std::array<int, 3> outer, std::array<char, 3> flag) {
  for (int i = 0; i < 3; ++i) corner_[3 * f + i] = v[i];
  for (int i = 0; i < 3; ++i) {
    const int h = 3 * f + i;
    flag_[h] = flag[i];
    opp_[h] = outer[i];
    if (outer[i] >= 0) opp_[outer[i]] = h;
    out_[v[i]] = h;
  }
}

int HalfedgeMesh::split(int h) {
  const int o = opp_[h];
  const int a = origin(h), b = target(h), c = origin(prev(h)), d = origin(prev(o));
  const int bc = opp_[next(h)], ca = opp_[prev(h)], ad = opp_[next(o)], db = opp_[prev(o)];
  const char fab = flag_[h], fbc = flag_[next(h)], fca = flag_[prev(h)], fad = flag_[next(o)],
             fdb = flag_[prev(o)];
  const int m = static_cast<int>(out_.size());
  out_.push_back(-1);
  valence_.push_back(4);
  ++valence_[c];
  ++valence_[d];
  const int f0 = face(h), f1 = face(o), f2 = face_count(), f3 = f2 + 1;
  corner_.resize(corner_.size() + 6);
  opp_.resize(opp_.size() + 6, -1);
  flag_.resize(flag_.size() + 6, 0);
  // f0 = (a, m, c), f2 = (m, b, c), f1 = (m, a, d), f3 = (b, m, d).
  set_face(f0, {a, m, c}, {-1, -1, ca}, {fab, 0, fca});
  set_face(f2, {m, b, c}, {-1, bc, -1}, {fab, fbc, 0});
  set_face(f1, {m, a, d}, {-1, ad, -1}, {fab, fad, 0});
  set_face(f3, {b, m, d}, {-1, -1, db}, {fab, 0, fdb});
  auto link = [&](int x, int y) {
    opp_[x] = y;
    opp_[y] = x;
  };
  link(3 * f0 + 0, 3 * f1 + 0);  // a-m
  link(3 * f2 + 0, 3 * f3 + 0);  // m-b
  link(3 * f0 + 1, 3 * f2 + 2);  // m-c
  link(3 * f1 + 2, 3 * f3 + 1);  // m-d
  return m;
}

bool HalfedgeMesh::collapse_ok(int h) const {
  const int a = origin(h), b = target(h);
  const int c = origin(prev(h)), d = origin(prev(opp_[h]));
  if (c == d) return false;
  // b's ring on the stack (no allocation in the remesher's inner loop); a huge fan takes a vector.
  constexpr size_t kSmall = 64;
  std::array<int, kSmall> small;
  std::vector<int> large;
  size_t nb = 0;
  const int hb = out_[b];
  int g = hb;
  do {
    if (nb == kSmall) {
      ring(b, large);
      break;
    }
    small[nb++] = target(g);
    g = rotate(g);
  } while (g != hb);
  const int* rb = large.empty() ? small.data() : large.data();
  if (!large.empty()) nb = large.size();
  const size_t na = static_cast<size_t>(valence(a));
  if (na < 3 || nb < 3) return false;
  // After the collapse c and d lose an edge: both must keep at least three.
  if (valence(c) <= 3 || valence(d) <= 3) return false;
  int shared = 0;
  const int ha = out_[a];
  g = ha;
  do {
    const int x = target(g);
    if (std::find(rb, rb + nb, x) != rb + nb) {
      if (x != c && x != d) return false;
      ++shared;
    }
    g = rotate(g);
  } while (g != ha);
  return shared == 2 && na + nb > 6;
}

void HalfedgeMesh::collapse(int h) {
  const int o = opp_[h];
  const int a = origin(h), b = target(h), c = origin(prev(h)), d = origin(prev(o));
  // Every face around a (but the two on the edge) now uses b.
  for (int g = rotate(h); g != h; g = rotate(g)) {
    const int f = face(g);
    if (f == face(o)) continue;
    corner_[g] = b;
  }
  // The two faces on the edge go; their outer edges are glued pairwise.
  const int x1 = opp_[next(h)], x2 = opp_[prev(h)];  // c->b and a->c (now b->c)
  const int y1 = opp_[next(o)], y2 = opp_[prev(o)];  // d->a (now d->b) and b->d
  const char fx = static_cast<char>(flag_[next(h)] || flag_[prev(h)]);
  const char fy = static_cast<char>(flag_[next(o)] || flag_[prev(o)]);
  opp_[x1] = x2;
  opp_[x2] = x1;
  flag_[x1] = flag_[x2] = fx;
  opp_[y1] = y2;
  opp_[y2] = y1;
  flag_[y1] = flag_[y2] = fy;
  out_[b] = x2;
  out_[c] = x1;
  out_[d] = y1;
  out_[a] = -1;
  valence_[b] += valence_[a] - 4;
  --valence_[c];
  --valence_[d];
  valence_[a] = 0;
  for (int f : {face(h), face(o)})
    for (int i = 0; i < 3; ++i) corner_[3 * f + i] = -1;
}

bool HalfedgeMesh::flip_ok(int h) const {
  const int o = opp_[h];
  const int c = origin(prev(h)), d = origin(prev(o));
  if (c == d) return false;
  if (valence(origin(h)) <= 3 || valence(target(h)) <= 3) return false;
  return find_halfedge(c, d) < 0;
}

void HalfedgeMesh::flip(int h) {
  const int o = opp_[h];
  const int a = origin(h), b = target(h), c = origin(prev(h)), d = origin(prev(o));
  const int bc = opp_[next(h)], ca = opp_[prev(h)], ad = opp_[next(o)], db = opp_[prev(o)];
  const char fbc = flag_[next(h)], fca = flag_[prev(h)], fad = flag_[next(o)], fdb = flag_[prev(o)];
  const int f0 = face(h), f1 = face(o);
  // f0 = (a, d, c), f1 = (d, b, c): the quad a d b c cut along d-c.
  --valence_[a];
  --valence_[b];
  ++valence_[c];
  ++valence_[d];
  set_face(f0, {a, d, c}, {ad, -1, ca}, {fad, 0, fca});
  set_face(f1, {d, b, c}, {db, bc, -1}, {fdb, fbc, 0});
  opp_[3 * f0 + 1] = 3 * f1 + 2;
  opp_[3 * f1 + 2] = 3 * f0 + 1;
}

std::string HalfedgeMesh::check() const {
  for (int f = 0; f < face_count(); ++f) {
    if (!face_alive(f)) continue;
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * f + i, o = opp_[h];
      if (o < 0 || !face_alive(face(o)))
        return "face " + std::to_string(f) + ": edge " + std::to_string(i) + " has no live twin";
      if (opp_[o] != h) return "twin of twin differs at half-edge " + std::to_string(h);
      if (origin(o) != target(h) || target(o) != origin(h))
        return "twin runs the wrong way at " + std::to_string(h);
      if (flag_[o] != flag_[h]) return "flag differs on the two halves of " + std::to_string(h);
      if (out_[origin(h)] < 0) return "vertex " + std::to_string(origin(h)) + " in a face but dead";
    }
  }
  for (int v = 0; v < vertex_count(); ++v) {
    if (out_[v] < 0) continue;
    if (!face_alive(face(out_[v])) || origin(out_[v]) != v)
      return "vertex " + std::to_string(v) + ": bad outgoing";
    int n = 0;
    for (int h = rotate(out_[v]); h != out_[v]; h = rotate(h))
      if (origin(h) != v || ++n > 1000) return "vertex " + std::to_string(v) + ": broken fan";
    if (n + 1 != valence_[v])
      return "vertex " + std::to_string(v) + ": kept valence differs from its fan";
  }
  return "";
}

}  // namespace smoothsketch::surface
