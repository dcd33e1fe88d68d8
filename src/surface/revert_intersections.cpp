// SPDX-License-Identifier: GPL-3.0-or-later
// Local mending of self-intersections that smoothing introduced (see surface_steps.hpp).
#include "smoothsketch/self_intersections.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// More intersecting pairs than this: not a local defect, so not mended locally.
constexpr size_t kMaxLocalPairs = 20000;
}  // namespace

bool revert_where_intersecting(TriMesh& m, const TriMesh& safe, int& reverted,
                               const Deadline& deadline) {
  constexpr int kRounds = 4;
  VertexNeighbours nbr;  // built at the first intersection
  std::vector<char> done(m.vertices.size(), 0);
  std::vector<int> moved_faces;  // faces with a reverted corner
  for (int round = 0; round <= kRounds; ++round) {
    deadline.check("the surface stage's self-intersection test");
    // After the first full test, only faces that moved back can meet anything (the rest were
    // clear of each other, or the pairs they formed were reverted).
    const auto pairs = round == 0
                           ? self_intersecting_pairs(m, kMaxLocalPairs)
                           : self_intersecting_pairs_touching(m, moved_faces, kMaxLocalPairs);
    if (pairs.empty()) return true;
    if (round == kRounds || pairs.size() >= kMaxLocalPairs) return false;
    if (nbr.start.empty()) nbr = vertex_neighbours(m);
    // Breadth-first from the intersecting faces' vertices, round + 1 rings out, each vertex
    // visited once.
    std::vector<char> seen(m.vertices.size(), 0);
    std::vector<int> front;
    for (auto [f, g] : pairs)
      for (int face : {f, g})
        for (int v : m.faces[face])
          if (!seen[v]) {
            seen[v] = 1;
            front.push_back(v);
          }
    for (int ring = 0; ring <= round + 1 && !front.empty(); ++ring) {
      std::vector<int> next;
      for (int v : front) {
        if (!done[v]) {
          done[v] = 1;
          m.vertices[v] = safe.vertices[v];
          ++reverted;
        }
        if (ring <= round)
          for (int i = nbr.start[v]; i < nbr.start[v + 1]; ++i)
            if (const int w = nbr.neighbour[i]; !seen[w]) {
              seen[w] = 1;
              next.push_back(w);
            }
      }
      front.swap(next);
    }
    moved_faces.clear();
    for (size_t f = 0; f < m.faces.size(); ++f)
      for (int v : m.faces[f])
        if (done[v]) {
          moved_faces.push_back(static_cast<int>(f));
          break;
        }
  }
  return false;
}

}  // namespace smoothsketch::surface
