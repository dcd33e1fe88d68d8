// SPDX-License-Identifier: GPL-3.0-or-later
// SVG geometry: affine transforms (the `transform` attribute) and path-data flattening.
#pragma once
#include <string>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::svg {

// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  // this * o: apply o first.
  Affine then_after(const Affine& o) const {
    return {a * o.a + c * o.b, b * o.a + d * o.b,     a * o.c + c * o.d,
            b * o.c + d * o.d, a * o.e + c * o.f + e, b * o.e + d * o.f + f};
  }
  double max_scale() const;  // largest singular value
  double det() const { return a * d - b * c; }
};

// Parses a transform list ("translate(10,20) rotate(45 0 0) ..."); throws std::runtime_error
// with a short description on bad syntax.
Affine parse_transform(const std::string& text);

// A flattened subpath in viewport coordinates.
struct Subpath {
  std::vector<Vec2> points;
  bool closed = false;
};

// Flattens SVG path data under `m`; curves and arcs are subdivided until they deviate
// less than `tolerance` (viewport units) from the polyline. Throws std::runtime_error
// naming the character position on bad syntax. `max_points` bounds the output.
std::vector<Subpath> flatten_path(const std::string& d, const Affine& m, double tolerance,
                                  std::size_t max_points);

// Points of an ellipse arc centred at (cx, cy) with radii rx, ry (axis rotated by phi
// radians), from angle t0 through dt, flattened under m to `tolerance`; the first point
// is included, the last too.
void flatten_ellipse_arc(std::vector<Vec2>& out, Vec2 center, double rx, double ry, double phi,
                         double t0, double dt, const Affine& m, double tolerance,
                         bool include_first);

// Parses a list of numbers (polyline/polygon points, viewBox); throws on junk.
std::vector<double> parse_number_list(const std::string& text);

}  // namespace smoothsketch::svg
