// SPDX-License-Identifier: GPL-3.0-or-later
// The self-intersection test (see self_intersections.hpp): the answers of CGAL PMP's
// self_intersections without testing every pair of faces around each vertex.
//
// CGAL tests every pair of non-degenerate faces whose closed boxes overlap, so its pairs are
// (f, f) for each face with collinear corners, then the face pairs its exact test accepts. Here:
// - pairs sharing a vertex: only where no shared vertex has a certified star (vertex_stars.hpp:
//   such a star projects one-to-one, so its faces meet only along the edges / the vertex they
//   share, which CGAL's test accepts as no intersection); the others get CGAL's own test;
// - pairs sharing no vertex: the face hierarchy's box overlaps, then the exact triangle test.
#include <algorithm>
#include <array>
#include <cmath>

#include "exact_face_pairs.hpp"
#include "face_bvh.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "vertex_stars.hpp"

namespace smoothsketch {

namespace {
using Pairs = std::vector<std::pair<int, int>>;

// The least extent of a mesh the star certificates handle: below it their products of
// coordinate differences underflow.
constexpr double kMinExtent = 1e-30;

struct Found {
  Pairs pairs;
  size_t max_pairs;
  bool add(int f, int g) {  // false once there are enough
    pairs.emplace_back(f, g);
    return !(max_pairs && pairs.size() >= max_pairs);
  }
};

// CGAL's test of two faces sharing one vertex or an edge (do_faces_intersect).
bool adjacent_faces_intersect(const TriMesh& m, const Tri& f, const Tri& g) {
  const auto& p = m.vertices;
  for (int i = 0; i < 3; ++i)  // a shared edge: f holds x -> y, g holds y -> x
    for (int j = 0; j < 3; ++j)
      if (f[i] == g[(j + 1) % 3] && f[(i + 1) % 3] == g[j])
        return eval::edge_pair_overlaps(p[f[i]], p[f[(i + 1) % 3]], p[f[(i + 2) % 3]],
                                        p[g[(j + 2) % 3]]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (f[i] == g[j]) {
        const Vec3 tf[3] = {p[f[0]], p[f[1]], p[f[2]]}, tg[3] = {p[g[0]], p[g[1]], p[g[2]]};
        const Vec3 of[2] = {p[f[(i + 1) % 3]], p[f[(i + 2) % 3]]},
                   og[2] = {p[g[(j + 1) % 3]], p[g[(j + 2) % 3]]};
        return eval::vertex_pair_intersects(tf, of, tg, og);
      }
  return false;
}

// The pairs, of which at least one face is chosen when `chosen` is not empty (indexed by face).
Pairs find_pairs(const TriMesh& m, const eval::VertexStars& stars, const std::vector<char>& chosen,
                 size_t max_pairs) {
  const size_t nf = m.faces.size();
  auto wanted = [&](int f) { return chosen.empty() || chosen[f]; };
  Found found{{}, max_pairs};
  // Degenerate faces. A face in a certified star projects to a proper triangle: not degenerate.
  std::vector<char> degenerate(nf, 0);
  for (size_t f = 0; f < nf; ++f) {
    const Tri& t = m.faces[f];
    if (stars.certified[t[0]] || stars.certified[t[1]] || stars.certified[t[2]]) continue;
    if (!eval::collinear_exact(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]])) continue;
    degenerate[f] = 1;
    if (wanted(static_cast<int>(f)) && !found.add(static_cast<int>(f), static_cast<int>(f)))
      return found.pairs;
  }
  // Pairs sharing a vertex, none of their shared vertices certified: tested at the least one.
  const auto nv = static_cast<int>(m.vertices.size());
  for (int v = 0; v < nv; ++v) {
    if (stars.certified[v]) continue;
    for (int a = stars.first[v]; a < stars.first[v + 1]; ++a)
      for (int b = a + 1; b < stars.first[v + 1]; ++b) {
        const int f = stars.face[a], g = stars.face[b];
        if (degenerate[f] || degenerate[g] || !(wanted(f) || wanted(g))) continue;
        const Tri& tf = m.faces[f];
        const Tri& tg = m.faces[g];
        bool skip = false;
        for (int x : tf)
          if (x != v && std::find(tg.begin(), tg.end(), x) != tg.end())
            skip = skip || stars.certified[x] || x < v;
        if (skip) continue;
        if (adjacent_faces_intersect(m, tf, tg) && !found.add(f, g)) return found.pairs;
      }
  }
  // Pairs sharing no vertex.
  std::vector<int> held;
  held.reserve(nf);
  for (size_t f = 0; f < nf; ++f)
    if (!degenerate[f]) held.push_back(static_cast<int>(f));
  const eval::FaceBvh bvh(m, held);
  bvh.disjoint_overlapping_pairs(chosen, [&](int f, int g) {
    const Tri& a = m.faces[f];
    const Tri& b = m.faces[g];
    const Vec3 ta[3] = {m.vertices[a[0]], m.vertices[a[1]], m.vertices[a[2]]};
    const Vec3 tb[3] = {m.vertices[b[0]], m.vertices[b[1]], m.vertices[b[2]]};
    return !eval::triangles_intersect(ta, tb) || found.add(f, g);
  });
  return found.pairs;
}

// The faces whose closed boxes overlap the box of a chosen face (the chosen ones included):
// chosen boxes hashed into a uniform grid of cells as large as the largest of them, then
// every face's box looked up in the cells it covers.
std::vector<int> faces_near(const TriMesh& m, const std::vector<int>& chosen) {
  using Box = std::array<double, 6>;
  auto box_of = [&](int f) {
    Box b{1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    for (int v : m.faces[f])
      for (int k = 0; k < 3; ++k) {
        b[k] = std::min(b[k], m.vertices[v][k]);
        b[3 + k] = std::max(b[3 + k], m.vertices[v][k]);
      }
    return b;
  };
  std::vector<Box> boxes;
  boxes.reserve(chosen.size());
  double cell = 0;
  for (int f : chosen) {
    boxes.push_back(box_of(f));
    for (int k = 0; k < 3; ++k) cell = std::max(cell, boxes.back()[3 + k] - boxes.back()[k]);
  }
  const size_t nf = m.faces.size();
  std::vector<int> near;
  auto overlaps = [](const Box& a, const Box& b) {
    return a[0] <= b[3] && b[0] <= a[3] && a[1] <= b[4] && b[1] <= a[4] && a[2] <= b[5] &&
           b[2] <= a[5];
  };
  if (!(cell > 0) || !std::isfinite(cell) || boxes.size() < 8) {
    for (size_t f = 0; f < nf; ++f) {
      const Box b = box_of(static_cast<int>(f));
      for (const Box& c : boxes)
        if (overlaps(b, c)) {
          near.push_back(static_cast<int>(f));
          break;
        }
    }
    return near;
  }
  // Cells keyed by their integer coordinates, sorted (no hashing); a chosen box covers at most
  // 2 cells per axis, a face's box as many as its size asks for (capped: then every box is tried).
  auto cell_of = [&](double x) { return static_cast<long long>(std::floor(x / cell)); };
  using Key = std::array<long long, 3>;
  std::vector<std::pair<Key, int>> grid;
  for (size_t i = 0; i < boxes.size(); ++i)
    for (long long x = cell_of(boxes[i][0]); x <= cell_of(boxes[i][3]); ++x)
      for (long long y = cell_of(boxes[i][1]); y <= cell_of(boxes[i][4]); ++y)
        for (long long z = cell_of(boxes[i][2]); z <= cell_of(boxes[i][5]); ++z)
          grid.push_back({{x, y, z}, static_cast<int>(i)});
  std::sort(grid.begin(), grid.end());
  for (size_t f = 0; f < nf; ++f) {
    const Box b = box_of(static_cast<int>(f));
    const long long x0 = cell_of(b[0]), x1 = cell_of(b[3]), y0 = cell_of(b[1]), y1 = cell_of(b[4]),
                    z0 = cell_of(b[2]), z1 = cell_of(b[5]);
    bool hit = false;
    if ((x1 - x0 + 1) * (y1 - y0 + 1) * (z1 - z0 + 1) > 64) {
      for (const Box& c : boxes) hit = hit || overlaps(b, c);
    } else {
      for (long long x = x0; x <= x1 && !hit; ++x)
        for (long long y = y0; y <= y1 && !hit; ++y)
          for (long long z = z0; z <= z1 && !hit; ++z) {
            auto it =
                std::lower_bound(grid.begin(), grid.end(), std::pair<Key, int>{{x, y, z}, -1});
            for (; it != grid.end() && it->first == Key{x, y, z} && !hit; ++it)
              hit = overlaps(b, boxes[it->second]);
          }
    }
    if (hit) near.push_back(static_cast<int>(f));
  }
  return near;
}

// The fast test applies: coordinates the float boxes hold, a mesh not so small that the
// certificates' products of coordinate differences underflow (a drawing near 1e-300: every
// star would fail, and each adjacent pair go to exact arithmetic, 100x slower than CGAL's
// own order of tests), and an oriented manifold (else CGAL decides what it accepts, and
// says why it does not).
bool fast_test_applies(const TriMesh& mesh, const eval::VertexStars& stars) {
  if (!stars.manifold) return false;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Vec3& p : mesh.vertices)
    for (int k = 0; k < 3; ++k) {
      if (!(std::abs(p[k]) < eval::kMaxBoxCoordinate)) return false;
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  return mesh.vertices.empty() ||
         std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}) > kMinExtent;
}
}  // namespace

std::vector<std::pair<int, int>> self_intersecting_pairs(const TriMesh& mesh, size_t max_pairs) {
  const eval::VertexStars stars = eval::vertex_stars(mesh);
  if (!fast_test_applies(mesh, stars)) return self_intersecting_pairs_reference(mesh, max_pairs);
  return find_pairs(mesh, stars, {}, max_pairs);
}

std::vector<std::pair<int, int>> self_intersecting_pairs_touching(const TriMesh& mesh,
                                                                  const std::vector<int>& faces,
                                                                  size_t max_pairs) {
  // Only faces whose boxes overlap a chosen face's box can meet one: the test runs on the
  // mesh cut down to those (a few hundred faces where mending moved some back, not the whole
  // mesh). Their vertices on the cut have open fans, which are never certified, so pairs there
  // get the exact test: the same answers, found locally.
  const size_t nf = mesh.faces.size();
  std::vector<int> chosen;
  std::vector<char> is_chosen(nf, 0);
  for (int f : faces)
    if (f >= 0 && static_cast<size_t>(f) < nf && !is_chosen[f]) {
      is_chosen[f] = 1;
      chosen.push_back(f);
    }
  if (chosen.empty()) return {};
  const std::vector<int> near = faces_near(mesh, chosen);
  if (2 * near.size() < nf) {
    TriMesh local;
    std::vector<int> local_vertex(mesh.vertices.size(), -1);
    std::vector<char> local_chosen(near.size(), 0);
    local.faces.reserve(near.size());
    bool valid = true;
    for (size_t i = 0; i < near.size() && valid; ++i) {
      Tri t = mesh.faces[near[i]];
      for (int& v : t) {
        if (v < 0 || static_cast<size_t>(v) >= mesh.vertices.size()) {
          valid = false;
          break;
        }
        if (local_vertex[v] < 0) {
          local_vertex[v] = static_cast<int>(local.vertices.size());
          local.vertices.push_back(mesh.vertices[v]);
        }
        v = local_vertex[v];
      }
      local.faces.push_back(t);
      local_chosen[i] = is_chosen[near[i]];
    }
    // (A cut that leaves a vertex two separate fans is not a manifold: the whole mesh then.)
    if (valid) {
      const eval::VertexStars stars = eval::vertex_stars(local);
      if (fast_test_applies(local, stars)) {
        Pairs out = find_pairs(local, stars, local_chosen, max_pairs);
        for (auto& [f, g] : out) {
          f = near[f];
          g = near[g];
        }
        return out;
      }
    }
  }
  const eval::VertexStars stars = eval::vertex_stars(mesh);
  if (!fast_test_applies(mesh, stars))
    return self_intersecting_pairs_touching_reference(mesh, faces, max_pairs);
  return find_pairs(mesh, stars, is_chosen, max_pairs);
}

}  // namespace smoothsketch
