// SPDX-License-Identifier: GPL-3.0-or-later
// Small value types shared by every stage: 2D/3D points, the drawing's frame, a triangle mesh.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace smoothsketch {

struct Vec2 {
  double x = 0, y = 0;
  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
  friend bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
};
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
// cross(a,b) = a_x b_y - a_y b_x, in the world frame (y up): > 0 when b turns left of a.
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline Vec2 normalized(Vec2 a) {
  double n = norm(a);
  return n > 0 ? Vec2{a.x / n, a.y / n} : Vec2{0, 0};
}
// Left normal J t = (-t_y, t_x) in the world frame.
inline Vec2 left_normal(Vec2 t) { return {-t.y, t.x}; }

// Squared distance from p to the segment ab.
inline double point_segment_distance2(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / std::max(dot(ab, ab), 1e-300), 0.0, 1.0);
  const Vec2 d = a + t * ab - p;
  return dot(d, d);
}

using Vec3 = std::array<double, 3>;
using Tri = std::array<int, 3>;

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// "(x, y)" with 6 significant digits: how every message prints a point.
std::string point_text(Vec2 p);

// Maps screen coordinates to the normalized world frame (y up, drawing in [-1,1]^2, the
// paper's frame) and back. world = scale * (x_s - cx, -(y_s - cy)).
struct Frame {
  double scale = 1, cx = 0, cy = 0;
  Vec2 to_world(Vec2 s) const { return {scale * (s.x - cx), -scale * (s.y - cy)}; }
  Vec2 to_screen(Vec2 w) const { return {w.x / scale + cx, -w.y / scale + cy}; }
  // Mesh output: world (x, y, z) normalized -> drawing units with y = -y_screen.
  Vec3 to_output(const Vec3& w) const {
    return {w[0] / scale + cx, w[1] / scale - cy, w[2] / scale};
  }
  // A world point as messages print it: in the drawing's coordinates.
  std::string where(Vec2 w) const { return point_text(to_screen(w)); }
};

// Indexed triangle mesh, counter-clockwise faces seen from outside.
struct TriMesh {
  std::vector<Vec3> vertices;
  std::vector<Tri> faces;
};

}  // namespace smoothsketch
