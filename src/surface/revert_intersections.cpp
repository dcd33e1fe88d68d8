// Local mending of self-intersections that smoothing introduced (see surface_steps.hpp).
#include "smoothsketch/self_intersections.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// More intersecting pairs than this: not a local defect, so not mended locally.
constexpr size_t kMaxLocalPairs = 20000;
}  // namespace

bool revert_where_intersecting(TriMesh& m, const TriMesh& safe, int& reverted, const Deadline& deadline) {
  constexpr int kRounds = 4;
  std::vector<int> nbr_start, nbr;  // neighbours, CSR (built at the first intersection)
  std::vector<char> done(m.vertices.size(), 0);
  std::vector<int> moved_faces;  // faces with a reverted corner
  for (int round = 0; round <= kRounds; ++round) {
    deadline.check("the surface stage's self-intersection test");
    // After the first full test, only faces that moved back can meet anything (the rest were
    // clear of each other, or the pairs they formed were reverted).
    const auto pairs = round == 0 ? self_intersecting_pairs(m, kMaxLocalPairs)
                                  : self_intersecting_pairs_touching(m, moved_faces, kMaxLocalPairs);
    if (pairs.empty()) return true;
    if (round == kRounds || pairs.size() >= kMaxLocalPairs) return false;
    if (nbr_start.empty()) {
      // Each edge once per end (a closed mesh lists it in two faces, once each way).
      nbr_start.assign(m.vertices.size() + 1, 0);
      for (const Tri& t : m.faces)
        for (int v : t) ++nbr_start[v + 1];
      for (size_t v = 0; v < m.vertices.size(); ++v) nbr_start[v + 1] += nbr_start[v];
      nbr.resize(nbr_start.back());
      std::vector<int> fill(nbr_start.begin(), nbr_start.end() - 1);
      for (const Tri& t : m.faces)
        for (int k = 0; k < 3; ++k) nbr[fill[t[k]]++] = t[(k + 1) % 3];
    }
    // Breadth-first from the intersecting faces' vertices, round + 1 rings out, each vertex
    // visited once.
    std::vector<char> seen(m.vertices.size(), 0);
    std::vector<int> front;
    for (auto [f, g] : pairs)
      for (int face : {f, g})
        for (int v : m.faces[face])
          if (!seen[v]) seen[v] = 1, front.push_back(v);
    for (int ring = 0; ring <= round + 1 && !front.empty(); ++ring) {
      std::vector<int> next;
      for (int v : front) {
        if (!done[v]) done[v] = 1, m.vertices[v] = safe.vertices[v], ++reverted;
        if (ring <= round)
          for (int i = nbr_start[v]; i < nbr_start[v + 1]; ++i)
            if (!seen[nbr[i]]) seen[nbr[i]] = 1, next.push_back(nbr[i]);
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
