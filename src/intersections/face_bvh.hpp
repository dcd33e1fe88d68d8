// SPDX-License-Identifier: GPL-3.0-or-later
// A bounding-volume hierarchy over faces of a triangle mesh, for finding the pairs of faces that
// share no vertex and whose closed bounding boxes overlap (the candidates of the exact
// self-intersection test). Pairs sharing a vertex are skipped, not reported: on a fine mesh
// they are nearly all the box overlaps, and the test handles them per vertex star.
#pragma once
#include <array>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::eval {

// The magnitude below which a coordinate's float box, rounded outwards, stays finite.
inline constexpr double kMaxBoxCoordinate = 1e30;

class FaceBvh {
 public:
  // Holds the given faces of the mesh, whose coordinates must be finite and below
  // kMaxBoxCoordinate in magnitude. Boxes are in float, rounded outwards: they may overlap where
  // the exact ones only touch, never the other way round.
  FaceBvh(const TriMesh& mesh, const std::vector<int>& faces);

  // Calls visit(f, g) for each pair of held faces that share no vertex, whose boxes overlap and
  // of which at least one is marked (every pair when `marked` is empty; else it is indexed by
  // face). Stops as soon as visit returns false.
  template <class Visit>
  void disjoint_overlapping_pairs(const std::vector<char>& marked, Visit&& visit) const;

  static constexpr int kLeafFaces = 16;  // at most 48 vertices: the bits of vertices[] fit
  static_assert(3 * kLeafFaces <= 64 && kLeafFaces < 32);

 private:
  struct Node {
    std::array<float, 3> lo, hi;
    int child;  // the left child (the right one is child + 1), or -1 for a leaf
    int leaf;   // a leaf's index into leaves_
  };
  // A leaf's faces, their boxes side by side (unused slots hold empty boxes).
  struct alignas(16) Leaf {
    Leaf() {}  // filled by build(), not zeroed first
    float lo[3][kLeafFaces], hi[3][kLeafFaces];
    int face[kLeafFaces];
    Tri corner[kLeafFaces];
    uint64_t
        vertices[kLeafFaces];  // each face's corners as bits of the leaf's own vertex numbering
    int count;
  };
  using Visitor = bool (*)(void*, int, int);
  void build(int index, int begin, int end, const std::vector<uint64_t>& code,
             const std::vector<int>& face, const TriMesh& mesh, std::vector<int>& local);
  bool leaf_pairs(const Node& a, const Node& b, const std::vector<char>* marked, void* visit,
                  Visitor call) const;
  void traverse(const std::vector<char>& marked, void* visit, Visitor call) const;

  std::vector<Node> nodes_;  // the root first, children after their parents
  std::vector<Leaf> leaves_;
};

template <class Visit>
void FaceBvh::disjoint_overlapping_pairs(const std::vector<char>& marked, Visit&& visit) const {
  traverse(marked, &visit, [](void* v, int f, int g) {
    return (*static_cast<std::remove_reference_t<Visit>*>(v))(f, g);
  });
}

}  // namespace smoothsketch::eval
