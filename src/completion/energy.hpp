// SPDX-License-Identifier: GPL-3.0-or-later
// Pairwise completion energies of the paper (section 4.2), in the normalized [-1,1]^2 frame.
#pragma once
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::completion {

inline constexpr double kEpsilon1 = 0.3;   // E_endpoints = 0 up to this angle
inline constexpr double kEpsilon2 = 2.5;   // 1 up to this angle, e^(angle - eps2) beyond
inline constexpr int kEnergySamples = 16;  // uniform samples of each Bezier for E_curve

// Cubic Bezier approximating the elastica from (p0, d0) to (p3, d3): the handles are displaced
// along the unit tangents by 1/3 of the endpoint distance.
struct Bezier {
  Vec2 p0, p1, p2, p3;
  Vec2 at(double t) const;
};
Bezier elastica_bezier(Vec2 p0, Vec2 d0, Vec2 p3, Vec2 d3, double handle = 1.0 / 3);
std::vector<Vec2> sample(const Bezier& b, int segments);  // segments + 1 points, uniform in t

// E_curve = exp(sum l_i) * sum |dtheta_i| over the polylines (pieces joined at hidden cusps:
// the reversal at a cusp is not a turn of the curve and is not counted).
double curve_energy(const std::vector<std::vector<Vec2>>& pieces);
// The same sums for one Bezier sampled uniformly, added to `length` and `turning` without
// storing the samples: curve_energy's terms for a search's probe.
void add_curve_terms(const Bezier& b, int segments, double& length, double& turning);
// E_endpoints from the angle between the hidden curve's oriented tangents at its ends.
double endpoint_energy(double angle);
double angle_between(Vec2 a, Vec2 b);

// Rotation by `angle` (counter-clockwise, world frame).
Vec2 rotate(Vec2 v, double angle);
// Direction leaving a cusp that the contour reached going `arriving`: reversed, opened by
// `opening` radians toward the arriving branch's left, so the wedge is left of both branches.
Vec2 leave_cusp(Vec2 arriving, double opening);

}  // namespace smoothsketch::completion
