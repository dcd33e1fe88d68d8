// SPDX-License-Identifier: GPL-3.0-or-later
// A closed triangle mesh with implicit half-edges (3 f + i runs from corner i to corner i + 1
// of face f) and the three local operations of isotropic remeshing: split, collapse, flip.
// Flat arrays only, so the remesher's inner loops stay cheap; deleted faces and vertices are
// marked and dropped by the caller at the end.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::surface {

class HalfedgeMesh {
 public:
  // Throws Error unless every edge has exactly two faces of opposite direction and every
  // vertex's faces form one fan (vertices in no face are dead).
  HalfedgeMesh(const std::vector<Tri>& faces, int vertex_count,
               const std::vector<char>& edge_flag_of_halfedge);

  static int next(int h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static int prev(int h) { return h % 3 == 0 ? h + 2 : h - 1; }
  static int face(int h) { return h / 3; }
  int origin(int h) const { return corner_[h]; }
  int target(int h) const { return origin(next(h)); }
  int opposite(int h) const { return opp_[h]; }
  // A flagged edge (a fold) is flagged on both of its half-edges.
  bool flagged(int h) const { return flag_[h] != 0; }
  int outgoing(int v) const { return out_[v]; }
  // The next outgoing half-edge of origin(h), turning one face on.
  int rotate(int h) const { return opp_[prev(h)]; }

  int face_count() const { return static_cast<int>(corner_.size() / 3); }
  int vertex_count() const { return static_cast<int>(out_.size()); }
  bool face_alive(int f) const { return corner_[3 * f] >= 0; }
  bool vertex_alive(int v) const { return out_[v] >= 0; }
  Tri corners(int f) const { return {corner_[3 * f], corner_[3 * f + 1], corner_[3 * f + 2]}; }
  int valence(int v) const { return valence_[v]; }  // kept up to date by the operations
  // Vertices joined to v by an edge, in turning order.
  void ring(int v, std::vector<int>& out) const;
  // Half-edge a -> b, or -1.
  int find_halfedge(int a, int b) const;

  // Splits the edge of h at a new vertex (the returned index, which the caller must give a
  // position); the two new faces are face_count() - 2 and - 1 afterwards.
  int split(int h);
  // Whether removing origin(h) into target(h) keeps the mesh a closed 2-manifold (the link
  // condition: the two vertices share exactly the two opposite corners as neighbours).
  bool collapse_ok(int h) const;
  // Removes origin(h), merging it into target(h); call only when collapse_ok(h).
  void collapse(int h);
  // Whether the edge can be flipped without duplicating an edge.
  bool flip_ok(int h) const;
  void flip(int h);
  // The first broken invariant, or "" (for tests and debugging).
  std::string check() const;

 private:
  void set_face(int f, Tri v, std::array<int, 3> outer, std::array<char, 3> flag);
  int fan_size(int v) const;  // v's valence, counted by turning round it
  std::vector<int> corner_;   // corner i of face f at 3 f + i: the origin of half-edge 3 f + i
  std::vector<int> opp_;
  std::vector<char> flag_;
  std::vector<int> out_;
  std::vector<int> valence_;
};

}  // namespace smoothsketch::surface
