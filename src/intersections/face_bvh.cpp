// SPDX-License-Identifier: GPL-3.0-or-later
// The face hierarchy (see face_bvh.hpp): faces sorted along a Morton curve, cut where the codes'
// highest differing bit changes (octree-like cells), leaves of up to kLeafFaces faces whose
// boxes are tested side by side; traversed against itself.
#include "face_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace smoothsketch::eval {

namespace {
constexpr int kW = FaceBvh::kLeafFaces;
constexpr float kInf = std::numeric_limits<float>::infinity();

// Floats at or below / at or above x, |x| < kMaxBoxCoordinate (two units in the last place out,
// branch-free: f * 2^-22 is at least twice the spacing of floats around f, and adding the least
// normal float covers zero and subnormals; round-to-nearest cannot undo a step that large).
float down(double x) {
  const auto f = static_cast<float>(x);
  return f - (std::abs(f) * 0x1p-22f + std::numeric_limits<float>::min());
}
float up(double x) {
  const auto f = static_cast<float>(x);
  return f + (std::abs(f) * 0x1p-22f + std::numeric_limits<float>::min());
}

bool overlap(const std::array<float, 3>& alo, const std::array<float, 3>& ahi,
             const std::array<float, 3>& blo, const std::array<float, 3>& bhi) {
  return alo[0] <= bhi[0] && blo[0] <= ahi[0] && alo[1] <= bhi[1] && blo[1] <= ahi[1] &&
         alo[2] <= bhi[2] && blo[2] <= ahi[2];
}

template <class Node>
float extent(const Node& n) {
  return (n.hi[0] - n.lo[0]) + (n.hi[1] - n.lo[1]) + (n.hi[2] - n.lo[2]);
}

bool share_vertex(const Tri& a,
                  const Tri& b) {  // without branches: the answer is data, not a pattern
  int any = 0;  // ints, not bools: a bitwise or of bools is what clang warns about
  for (int i = 0; i < 3; ++i) any |= int(a[i] == b[0]) | int(a[i] == b[1]) | int(a[i] == b[2]);
  return any != 0;
}

// 16 bits of x spread to every third bit.
uint64_t spread(uint64_t x) {
  x &= 0xffff;
  x = (x | x << 16) & 0x0000ff0000ffULL;
  x = (x | x << 8) & 0x00f00f00f00fULL;
  x = (x | x << 4) & 0x0c30c30c30c3ULL;
  x = (x | x << 2) & 0x249249249249ULL;
  return x;
}

// Order of the keys (48 bits), by least-significant-digit radix sort.
std::vector<int> sorted_order(const std::vector<uint64_t>& key) {
  const size_t n = key.size();
  std::vector<int> order(n), other(n);
  for (size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  constexpr int kBits = 12, kBuckets = 1 << kBits;
  std::vector<int> count(kBuckets);
  for (int shift = 0; shift < 48; shift += kBits) {
    std::fill(count.begin(), count.end(), 0);
    for (size_t i = 0; i < n; ++i) ++count[(key[i] >> shift) & (kBuckets - 1)];
    int sum = 0;
    for (int& c : count) {
      sum += c;
      c = sum - c;
    }
    for (int i : order) other[count[(key[i] >> shift) & (kBuckets - 1)]++] = i;
    order.swap(other);
  }
  return order;
}

// The leaf's faces whose boxes overlap the box lo..hi, as bits.
unsigned overlap_mask(const float (&llo)[3][kW], const float (&lhi)[3][kW], int count,
                      const std::array<float, 3>& lo, const std::array<float, 3>& hi) {
#if defined(__SSE2__)
  static_assert(kW % 4 == 0);
  unsigned mask = 0;
  const __m128 h0 = _mm_set1_ps(hi[0]), h1 = _mm_set1_ps(hi[1]), h2 = _mm_set1_ps(hi[2]);
  const __m128 l0 = _mm_set1_ps(lo[0]), l1 = _mm_set1_ps(lo[1]), l2 = _mm_set1_ps(lo[2]);
  for (int k = 0; k < count; k += 4) {  // slots past count hold empty boxes
    const __m128 x = _mm_and_ps(_mm_cmple_ps(_mm_load_ps(&llo[0][k]), h0),
                                _mm_cmpge_ps(_mm_load_ps(&lhi[0][k]), l0));
    const __m128 y = _mm_and_ps(_mm_cmple_ps(_mm_load_ps(&llo[1][k]), h1),
                                _mm_cmpge_ps(_mm_load_ps(&lhi[1][k]), l1));
    const __m128 z = _mm_and_ps(_mm_cmple_ps(_mm_load_ps(&llo[2][k]), h2),
                                _mm_cmpge_ps(_mm_load_ps(&lhi[2][k]), l2));
    mask |= static_cast<unsigned>(_mm_movemask_ps(_mm_and_ps(x, _mm_and_ps(y, z)))) << k;
  }
  return mask;
#else
  unsigned mask = 0;
  for (int k = 0; k < count; ++k)
    mask |= static_cast<unsigned>(llo[0][k] <= hi[0] && lhi[0][k] >= lo[0] && llo[1][k] <= hi[1] &&
                                  lhi[1][k] >= lo[1] && llo[2][k] <= hi[2] && lhi[2][k] >= lo[2])
            << k;
  return mask;
#endif
}
}  // namespace

FaceBvh::FaceBvh(const TriMesh& mesh, const std::vector<int>& faces) {
  const size_t n = faces.size();
  if (n == 0) return;
  // Morton codes of the face centroids in the vertices' box (any order is correct; this one
  // keeps leaves compact).
  std::array<double, 3> lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  for (const Vec3& p : mesh.vertices)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  double scale[3];
  for (int k = 0; k < 3; ++k) scale[k] = hi[k] > lo[k] ? 65535.0 / (3 * (hi[k] - lo[k])) : 0.0;
  std::vector<uint64_t> key(n);
  for (size_t i = 0; i < n; ++i) {
    const Tri& t = mesh.faces[faces[i]];
    const Vec3 &p = mesh.vertices[t[0]], &q = mesh.vertices[t[1]], &r = mesh.vertices[t[2]];
    uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
      const double c = (p[k] + q[k] + r[k] - 3 * lo[k]) * scale[k];
      code |= spread(static_cast<uint64_t>(std::clamp(c, 0.0, 65535.0))) << k;
    }
    key[i] = code;
  }
  const std::vector<int> order = sorted_order(key);
  std::vector<uint64_t> code(n);
  std::vector<int> face(n);
  for (size_t i = 0; i < n; ++i) {
    code[i] = key[order[i]];
    face[i] = faces[order[i]];
  }
  nodes_.reserve(2 * n / kW + 16);
  leaves_.reserve(2 * n / kW + 16);
  nodes_.push_back({});
  std::vector<int> local(mesh.vertices.size(), -1);
  build(0, 0, static_cast<int>(n), code, face, mesh, local);
}

// Fills node `index` for the sorted faces [begin, end).
// `local` maps vertices to the leaf's numbering while the leaf is built (-1 elsewhere).
void FaceBvh::build(int index, int begin, int end, const std::vector<uint64_t>& code,
                    const std::vector<int>& face, const TriMesh& mesh, std::vector<int>& local) {
  Node node{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}, -1, -1};
  if (end - begin <= kW) {
    node.leaf = static_cast<int>(leaves_.size());
    Leaf& l = leaves_.emplace_back();
    l.count = end - begin;
    int distinct = 0;
    for (int s = 0; s < kW; ++s) {
      if (s >= l.count) {
        for (int k = 0; k < 3; ++k) {
          l.lo[k][s] = kInf;
          l.hi[k][s] = -kInf;
        }
        l.face[s] = -1;
        l.corner[s] = {-1, -1, -1};
        l.vertices[s] = 0;
        continue;
      }
      const Tri& t = mesh.faces[face[begin + s]];
      const Vec3 &p = mesh.vertices[t[0]], &q = mesh.vertices[t[1]], &r = mesh.vertices[t[2]];
      for (int k = 0; k < 3; ++k) {
        l.lo[k][s] = down(std::min(p[k], std::min(q[k], r[k])));
        l.hi[k][s] = up(std::max(p[k], std::max(q[k], r[k])));
        node.lo[k] = std::min(node.lo[k], l.lo[k][s]);
        node.hi[k] = std::max(node.hi[k], l.hi[k][s]);
      }
      l.face[s] = face[begin + s];
      l.corner[s] = t;
      l.vertices[s] = 0;
      for (int v : t) {
        if (local[v] < 0) local[v] = distinct++;
        l.vertices[s] |= uint64_t{1} << local[v];
      }
    }
    for (int s = 0; s < l.count; ++s)
      for (int v : l.corner[s]) local[v] = -1;
  } else {
    // Cut at the first code with the highest bit in which the range's codes differ (at the
    // middle when they are all equal).
    int mid = begin + (end - begin) / 2;
    if (const uint64_t x = code[begin] ^ code[end - 1]) {
      const uint64_t bit = uint64_t{1} << (63 - __builtin_clzll(x));
      mid = static_cast<int>(
          std::lower_bound(code.begin() + begin, code.begin() + end, code[end - 1] & ~(bit - 1)) -
          code.begin());
    }
    node.child = static_cast<int>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    build(node.child, begin, mid, code, face, mesh, local);
    build(node.child + 1, mid, end, code, face, mesh, local);
    const Node &a = nodes_[node.child], &b = nodes_[node.child + 1];
    for (int k = 0; k < 3; ++k) {
      node.lo[k] = std::min(a.lo[k], b.lo[k]);
      node.hi[k] = std::max(a.hi[k], b.hi[k]);
    }
  }
  nodes_[index] = node;
}

// The pairs between two leaves (the same node: within the leaf). False when visit said stop.
bool FaceBvh::leaf_pairs(const Node& na, const Node& nb, const std::vector<char>* marked,
                         void* visit, Visitor call) const {
  const Leaf& a = leaves_[na.leaf];
  const Leaf& b = leaves_[nb.leaf];
  if (&na == &nb) {
    for (int i = 0; i + 1 < a.count; ++i) {
      const bool mi = marked && (*marked)[a.face[i]];
      unsigned m = overlap_mask(a.lo, a.hi, a.count, {a.lo[0][i], a.lo[1][i], a.lo[2][i]},
                                {a.hi[0][i], a.hi[1][i], a.hi[2][i]});
      for (m &= ~((2u << i) - 1); m; m &= m - 1) {
        const int j = __builtin_ctz(m);
        if ((a.vertices[i] & a.vertices[j]) || (marked && !mi && !(*marked)[a.face[j]])) continue;
        if (!call(visit, a.face[i], a.face[j])) return false;
      }
    }
    return true;
  }
  // Only faces reaching into the other leaf's box can meet a face of it.
  unsigned ma = overlap_mask(a.lo, a.hi, a.count, nb.lo, nb.hi);
  if (!ma) return true;
  const unsigned mb = overlap_mask(b.lo, b.hi, b.count, na.lo, na.hi);
  for (; ma && mb; ma &= ma - 1) {
    const int i = __builtin_ctz(ma);
    const bool mi = marked && (*marked)[a.face[i]];
    unsigned m = overlap_mask(b.lo, b.hi, b.count, {a.lo[0][i], a.lo[1][i], a.lo[2][i]},
                              {a.hi[0][i], a.hi[1][i], a.hi[2][i]}) &
                 mb;
    for (; m; m &= m - 1) {
      const int j = __builtin_ctz(m);
      if (share_vertex(a.corner[i], b.corner[j]) || (marked && !mi && !(*marked)[b.face[j]]))
        continue;
      if (!call(visit, a.face[i], b.face[j])) return false;
    }
  }
  return true;
}

void FaceBvh::traverse(const std::vector<char>& marked, void* visit, Visitor call) const {
  if (nodes_.empty()) return;
  const std::vector<char>* mark = marked.empty() ? nullptr : &marked;
  // Which subtrees hold a marked face (children come after parents: one backward pass).
  std::vector<char> live;
  if (mark) {
    live.assign(nodes_.size(), 0);
    for (size_t k = nodes_.size(); k-- > 0;) {
      const Node& nd = nodes_[k];
      if (nd.child >= 0) {
        live[k] = live[nd.child] || live[nd.child + 1];
      } else {
        const Leaf& l = leaves_[nd.leaf];
        for (int s = 0; s < l.count && !live[k]; ++s) live[k] = marked[l.face[s]];
      }
    }
  }
  // Pairs of nodes still to visit, their boxes known to overlap (a == b: within a), last in
  // first out.
  std::vector<std::pair<int, int>> stack(64);
  size_t top = 0;
  auto push = [&](int a, int b) {
    if (top == stack.size()) stack.resize(2 * top);
    stack[top++] = {a, b};
  };
  auto push_if = [&](int a, int b) {
    const Node& na = nodes_[a];
    const Node& nb = nodes_[b];
    if (overlap(na.lo, na.hi, nb.lo, nb.hi) && (!mark || live[a] || live[b])) push(a, b);
  };
  push(0, 0);
  while (top) {
    const auto [a, b] = stack[--top];
    const Node& na = nodes_[a];
    const Node& nb = nodes_[b];
    if (a == b) {
      if (mark && !live[a]) continue;
      if (na.child < 0) {
        if (!leaf_pairs(na, na, mark, visit, call)) return;
      } else {
        push(na.child, na.child);
        push(na.child + 1, na.child + 1);
        push_if(na.child, na.child + 1);
      }
    } else if (na.child < 0 && nb.child < 0) {
      if (!leaf_pairs(na, nb, mark, visit, call)) return;
    } else if (nb.child < 0 || (na.child >= 0 && extent(na) >= extent(nb))) {  // open the larger
      push_if(na.child, b);
      push_if(na.child + 1, b);
    } else {
      push_if(a, nb.child);
      push_if(a, nb.child + 1);
    }
  }
}

}  // namespace smoothsketch::eval
