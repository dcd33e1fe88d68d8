// SPDX-License-Identifier: GPL-3.0-or-later
// Exact tests of one pair of triangles, the ones CGAL PMP's self_intersections applies (CGAL 5.5,
// do_faces_intersect), with the Epick kernel's exact predicates. Defined in the CGAL TU
// (self_intersections.cpp) so that no other file includes CGAL.
#pragma once
#include "smoothsketch/geometry.hpp"

namespace smoothsketch::eval {

// The three points are on one line (CGAL reports such a face as the pair (f, f)).
bool collinear_exact(const Vec3& p, const Vec3& q, const Vec3& r);

// Faces sharing the edge x-y, with third corners r (of the face holding x -> y) and s: they
// overlap when the four points are coplanar and r and s are on the same side of the edge.
bool edge_pair_overlaps(const Vec3& x, const Vec3& y, const Vec3& r, const Vec3& s);

// Faces sharing exactly one corner: f's edge opposite it meets g, or g's opposite edge meets f.
// fo and go are the edges opposite the shared corner.
bool vertex_pair_intersects(const Vec3 f[3], const Vec3 fo[2], const Vec3 g[3], const Vec3 go[2]);

// Faces sharing no corner: the closed triangles meet.
bool triangles_intersect(const Vec3 f[3], const Vec3 g[3]);

}  // namespace smoothsketch::eval
