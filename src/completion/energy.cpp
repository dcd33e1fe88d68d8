// SPDX-License-Identifier: GPL-3.0-or-later
#include "energy.hpp"

#include <cmath>
#include <numbers>

namespace smoothsketch::completion {

Vec2 Bezier::at(double t) const {
  const double s = 1 - t;
  return s * s * s * p0 + 3 * s * s * t * p1 + 3 * s * t * t * p2 + t * t * t * p3;
}

Bezier elastica_bezier(Vec2 p0, Vec2 d0, Vec2 p3, Vec2 d3, double handle) {
  const double h = norm(p3 - p0) * handle;
  return {p0, p0 + h * normalized(d0), p3 - h * normalized(d3), p3};
}

std::vector<Vec2> sample(const Bezier& b, int segments) {
  std::vector<Vec2> out;
  for (int i = 0; i <= segments; ++i) out.push_back(b.at(static_cast<double>(i) / segments));
  return out;
}

double curve_energy(const std::vector<std::vector<Vec2>>& pieces) {
  double length = 0, turning = 0;
  for (const auto& P : pieces) {
    for (size_t i = 1; i < P.size(); ++i) length += norm(P[i] - P[i - 1]);
    for (size_t i = 2; i < P.size(); ++i)
      turning += angle_between(P[i - 1] - P[i - 2], P[i] - P[i - 1]);
  }
  return std::exp(length) * turning;
}

void add_curve_terms(const Bezier& b, int segments, double& length, double& turning) {
  Vec2 prev = b.at(0), prev_step{0, 0};
  double piece_turning = 0;
  for (int i = 1; i <= segments; ++i) {
    const Vec2 q = b.at(static_cast<double>(i) / segments), step = q - prev;
    length += norm(step);
    if (i >= 2) piece_turning += angle_between(prev_step, step);
    prev = q, prev_step = step;
  }
  turning += piece_turning;
}

double angle_between(Vec2 a, Vec2 b) { return std::abs(std::atan2(cross(a, b), dot(a, b))); }

double endpoint_energy(double angle) {
  if (angle <= kEpsilon1) return 0;
  if (angle <= kEpsilon2) return 1;
  return std::exp(angle - kEpsilon2);
}

Vec2 rotate(Vec2 v, double a) {
  return {std::cos(a) * v.x - std::sin(a) * v.y, std::sin(a) * v.x + std::cos(a) * v.y};
}

Vec2 leave_cusp(Vec2 arriving, double opening) {
  return rotate(normalized(arriving), std::numbers::pi - opening);
}

}  // namespace smoothsketch::completion
