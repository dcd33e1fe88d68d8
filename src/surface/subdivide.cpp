// SPDX-License-Identifier: GPL-3.0-or-later
// One level of Loop subdivision with the folds kept on the drawing (see surface_steps.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "smoothsketch/error.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// Loop's weight for each neighbour of an even vertex of valence n.
double loop_beta(int n) {
  const double c = 0.375 + 0.25 * std::cos(2 * std::numbers::pi / n);
  return (0.625 - c * c) / n;
}
}  // namespace

void fade_shift(TriMesh& s, const std::vector<bool>& source, std::vector<Vec3> shift, int rings) {
  if (rings <= 0) return;
  const size_t n = s.vertices.size();
  const VertexNeighbours nb = vertex_neighbours(s);
  std::vector<int> ring(n, -1), front;
  for (size_t v = 0; v < n; ++v)
    if (source[v]) {
      ring[v] = 0;
      front.push_back(static_cast<int>(v));
    }
  for (int r = 1; r <= rings && !front.empty(); ++r) {
    std::vector<int> next;
    for (int v : front)
      for (int i = nb.start[v]; i < nb.start[v + 1]; ++i)
        if (const int w = nb.neighbour[i]; ring[w] < 0) {
          ring[w] = r;
          next.push_back(w);
        }
    const double fade = (1.0 - r / (rings + 1.0)) / (1.0 - (r - 1) / (rings + 1.0));
    for (int w : next) {
      double sx = 0, sy = 0;
      int k = 0;
      for (int i = nb.start[w]; i < nb.start[w + 1]; ++i)
        if (const int u = nb.neighbour[i]; ring[u] == r - 1) {
          sx += shift[u][0];
          sy += shift[u][1];
          ++k;
        }
      shift[w] = {fade * sx / k, fade * sy / k, 0};
      s.vertices[w][0] += shift[w][0];
      s.vertices[w][1] += shift[w][1];
    }
    front.swap(next);
  }
}

namespace {
// A fold edge parts two patches (patches are the faces of one facing between folds).
struct Folds {
  std::vector<char> edge_fold, vertex_fold;
  std::vector<int> fold_degree;
  std::vector<double> fold_z_sum;  // z of the fold neighbours
};

Folds fold_edges(const TriMesh& m, const EdgeTable& t, const std::vector<int>& face_patch) {
  const size_t nv = m.vertices.size(), ne = t.edges.size();
  Folds fd;
  fd.edge_fold.assign(ne, 0);
  fd.vertex_fold.assign(nv, 0);
  fd.fold_degree.assign(nv, 0);
  fd.fold_z_sum.assign(nv, 0.0);
  for (size_t e = 0; e < ne; ++e)
    if (face_patch[t.edge_faces[e][0]] != face_patch[t.edge_faces[e][1]]) {
      fd.edge_fold[e] = 1;
      for (int k = 0; k < 2; ++k) {
        const int v = t.edges[e][k];
        fd.vertex_fold[v] = 1;
        ++fd.fold_degree[v];
        fd.fold_z_sum[v] += m.vertices[t.edges[e][1 - k]][2];
      }
    }
  return fd;
}

// Even vertices: (1 - n beta) v + beta sum(neighbours).
void even_vertices(const TriMesh& m, const TriMesh& lin, const EdgeTable& t, Subdivision& out) {
  const size_t nv = m.vertices.size();
  TriMesh& s = out.mesh;
  std::vector<Vec3> sum(nv, Vec3{0, 0, 0});
  std::vector<int> valence(nv, 0);
  for (const auto& e : t.edges)
    for (int k = 0; k < 2; ++k) {
      const Vec3& q = m.vertices[e[1 - k]];
      Vec3& a = sum[e[k]];
      a[0] += q[0];
      a[1] += q[1];
      a[2] += q[2];
      ++valence[e[k]];
    }
  for (size_t v = 0; v < nv; ++v) {
    const Vec3& p = m.vertices[v];
    const double b = loop_beta(std::max(valence[v], 3));
    for (int k = 0; k < 3; ++k) s.vertices[v][k] = (1 - valence[v] * b) * p[k] + b * sum[v][k];
    out.linear.vertices[v] = lin.vertices[v];
  }
}

// Odd vertices: 3/8 of each end, 1/8 of each opposite corner.
void odd_vertices(const TriMesh& m, const TriMesh& lin, const EdgeTable& t, Subdivision& out) {
  const size_t nv = m.vertices.size(), ne = t.edges.size();
  TriMesh& s = out.mesh;
  auto opposite = [&](int f, int a, int b) {
    for (int v : m.faces[f])
      if (v != a && v != b) return v;
    return a;
  };
  for (size_t e = 0; e < ne; ++e) {
    const int a = t.edges[e][0], b = t.edges[e][1];
    const int c = opposite(t.edge_faces[e][0], a, b), d = opposite(t.edge_faces[e][1], a, b);
    const Vec3 &pa = m.vertices[a], &pb = m.vertices[b], &pc = m.vertices[c], &pd = m.vertices[d];
    for (int k = 0; k < 3; ++k) {
      s.vertices[nv + e][k] = 0.375 * (pa[k] + pb[k]) + 0.125 * (pc[k] + pd[k]);
      out.linear.vertices[nv + e][k] = 0.5 * (lin.vertices[a][k] + lin.vertices[b][k]);
    }
  }
}

// Folds stay over the drawing: x, y of a fold vertex as before (a new one at its edge's
// midpoint), z by the crease rule along the fold (a smooth curve in depth, not pulled
// toward whichever sheet has more vertices; where folds meet or end, z stays). Returns each
// vertex's shift in (x, y).
std::vector<Vec3> keep_folds_on_drawing(const TriMesh& m, const EdgeTable& t, const Folds& fd,
                                        Subdivision& out) {
  const size_t nv = m.vertices.size(), ne = t.edges.size();
  TriMesh& s = out.mesh;
  out.vertex_on_fold.assign(nv + ne, false);
  std::vector<Vec3> shift(nv + ne, Vec3{0, 0, 0});
  for (size_t v = 0; v < nv; ++v) {
    if (!fd.vertex_fold[v]) continue;
    const Vec3& p = m.vertices[v];
    Vec3& q = s.vertices[v];
    shift[v] = {p[0] - q[0], p[1] - q[1], 0};
    q[0] = p[0];
    q[1] = p[1];
    q[2] = fd.fold_degree[v] == 2 ? 0.75 * p[2] + 0.125 * fd.fold_z_sum[v] : p[2];
    out.vertex_on_fold[v] = true;
  }
  for (size_t e = 0; e < ne; ++e) {
    if (!fd.edge_fold[e]) continue;
    Vec3& q = s.vertices[nv + e];
    const Vec3 &pa = m.vertices[t.edges[e][0]], &pb = m.vertices[t.edges[e][1]];
    const Vec3 mid{0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])};
    shift[nv + e] = {mid[0] - q[0], mid[1] - q[1], 0};
    q = mid;
    out.vertex_on_fold[nv + e] = true;
  }
  return shift;
}

// Each face into four, in its patch.
void split_faces(const TriMesh& m, const EdgeTable& t, const std::vector<int>& face_patch,
                 Subdivision& out) {
  const size_t nv = m.vertices.size(), nf = m.faces.size();
  TriMesh& s = out.mesh;
  s.faces.reserve(4 * nf);
  out.face_patch.reserve(4 * nf);
  for (size_t f = 0; f < nf; ++f) {
    const Tri& tri = m.faces[f];
    const int ab = static_cast<int>(nv) + t.face_edges[f][0],
              bc = static_cast<int>(nv) + t.face_edges[f][1],
              ca = static_cast<int>(nv) + t.face_edges[f][2];
    for (const Tri& child :
         {Tri{tri[0], ab, ca}, Tri{ab, tri[1], bc}, Tri{ca, bc, tri[2]}, Tri{ab, bc, ca}}) {
      s.faces.push_back(child);
      out.face_patch.push_back(face_patch[f]);
    }
  }
  out.linear.faces = s.faces;
}
}  // namespace

Subdivision loop_subdivide(const TriMesh& m, const std::vector<int>& face_patch, int fade_rings,
                           const TriMesh* safe) {
  const size_t nv = m.vertices.size(), nf = m.faces.size();
  if (face_patch.size() != nf) throw Error("subdivision: one patch per face expected");
  const TriMesh& lin = safe ? *safe : m;
  if (lin.vertices.size() != nv || lin.faces.size() != nf)
    throw Error("subdivision: the safe mesh must share the faces");
  const EdgeTable t = edge_table(m);
  const size_t ne = t.edges.size();
  for (const auto& ef : t.edge_faces)
    if (ef[1] < 0) throw Error("subdivision needs a closed mesh");
  const Folds fd = fold_edges(m, t, face_patch);

  Subdivision out;
  out.mesh.vertices.resize(nv + ne);
  out.linear.vertices.resize(nv + ne);
  even_vertices(m, lin, t, out);
  odd_vertices(m, lin, t, out);
  const std::vector<Vec3> shift = keep_folds_on_drawing(m, t, fd, out);
  split_faces(m, t, face_patch, out);

  // Loop's averaging pulls a fold inward by about h^2 / (2 r) (h the edge, r the rim's
  // radius); putting only the fold back would crease the rim. The same shift, fading to zero
  // over `fade_rings` rings, moves the sheets next to it along: the rounded rim, moved out.
  fade_shift(out.mesh, out.vertex_on_fold, shift, fade_rings);
  return out;
}

}  // namespace smoothsketch::surface
