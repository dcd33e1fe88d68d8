// SPDX-License-Identifier: GPL-3.0-or-later
// The lift as a function over the embedding's triangles (see lift_surface.hpp).
#include "lift_surface.hpp"

#include <algorithm>
#include <cmath>

#include "smoothsketch/tolerances.hpp"

namespace smoothsketch::surface {

namespace {
// Gauss-Newton stops once a step is below this, squared, relative to the goal's position (a
// step of 1e-7 in the normalized frame, a ten-thousandth of a pixel in the drawing).
constexpr double kStepTolerance = 1e-14;
// A point whose least barycentric coordinate rounds to no further below 0 than this is inside
// the triangle: the walk stops instead of stepping back and forth across an edge.
constexpr double kInsideSlack = 1e-12;
// The height under the slope's sqrt(h) is at least this fraction of the face's largest corner
// height: the slope stays finite on a fold (h = 0), where sqrt(h)'s derivative is not.
constexpr double kMinRelativeHeight = 1e-6;
// Gradients of the barycentric coordinates of triangle f (constant over it).
std::array<Vec2, 3> bary_gradients(const TriMesh& m, int f) {
  const Vec3 &a = m.vertices[m.faces[f][0]], &b = m.vertices[m.faces[f][1]],
             &c = m.vertices[m.faces[f][2]];
  const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
  const double det = ux * vy - uy * vx;
  if (std::abs(det) < kNonZero) return {Vec2{0, 0}, Vec2{0, 0}, Vec2{0, 0}};
  const Vec2 g1{vy / det, -vx / det}, g2{-uy / det, ux / det};
  return {Vec2{-g1.x - g2.x, -g1.y - g2.y}, g1, g2};
}

// Corner values plus edge corrections from area-weighted per-(vertex, patch) gradients;
// slot[3 f + i] numbers face f's corner i's (vertex, patch).
PatchField quadratic_field(const TriMesh& m, const Patches& pt, const EdgeTable& edges,
                           const std::vector<int>& slot, int slots,
                           std::vector<std::array<double, 3>> corner) {
  const size_t nf = m.faces.size();
  std::vector<std::array<double, 3>> grad(slots, {0.0, 0.0, 0.0});  // gx, gy, weight
  for (size_t f = 0; f < nf; ++f) {
    const auto gb = bary_gradients(m, static_cast<int>(f));
    Vec2 g{0, 0};
    for (int i = 0; i < 3; ++i) g = g + corner[f][i] * gb[i];
    const double area = planar_area(m.vertices[m.faces[f][0]], m.vertices[m.faces[f][1]],
                                    m.vertices[m.faces[f][2]]);
    for (int i = 0; i < 3; ++i) {
      auto& acc = grad[slot[3 * f + i]];
      acc[0] += area * g.x;
      acc[1] += area * g.y;
      acc[2] += area;
    }
  }
  PatchField out;
  out.bubble.assign(nf, {0, 0, 0});
  for (size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      // Folds stay straight in every field (their split points are chord midpoints).
      if (pt.edge_is_fold[edges.face_edges[f][k]]) continue;
      const int i = m.faces[f][k], j = m.faces[f][(k + 1) % 3];
      const auto& gi = grad[slot[3 * f + k]];
      const auto& gj = grad[slot[3 * f + (k + 1) % 3]];
      if (!(gi[2] > 0) || !(gj[2] > 0)) continue;
      const double ex = m.vertices[j][0] - m.vertices[i][0],
                   ey = m.vertices[j][1] - m.vertices[i][1];
      out.bubble[f][k] =
          ((gi[0] / gi[2] - gj[0] / gj[2]) * ex + (gi[1] / gi[2] - gj[1] / gj[2]) * ey) / 8;
    }
  out.corner = std::move(corner);
  return out;
}

}  // namespace

double PatchField::value(int f, const std::array<double, 3>& b) const {
  double x = 0;
  for (int i = 0; i < 3; ++i) x += b[i] * corner[f][i] + 4 * b[i] * b[(i + 1) % 3] * bubble[f][i];
  return x;
}

Vec2 PatchField::gradient(int f, const std::array<double, 3>& b,
                          const std::array<Vec2, 3>& gb) const {
  Vec2 g{0, 0};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    g = g + corner[f][i] * gb[i] + 4 * bubble[f][i] * (b[i] * gb[j] + b[j] * gb[i]);
  }
  return g;
}

namespace {
// Each face's neighbour across its edge (i, i + 1) inside its patch, else -1.
std::vector<std::array<int, 3>> patch_neighbours(const TriMesh& m, const Patches& pt,
                                                 const EdgeTable& edges) {
  const size_t nf = m.faces.size();
  std::vector<std::array<int, 3>> neighbour(nf, {-1, -1, -1});
  for (size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int e = edges.face_edges[f][i];
      if (pt.edge_is_fold[e]) continue;
      const auto [f0, f1] = edges.edge_faces[e];
      neighbour[f][i] = f0 == static_cast<int>(f) ? f1 : f0;
    }
  return neighbour;
}

// The faces around each vertex (CSR: start, faces).
void faces_around_vertices(const TriMesh& m, std::vector<int>& start, std::vector<int>& faces) {
  const size_t nf = m.faces.size();
  start.assign(m.vertices.size() + 1, 0);
  for (const Tri& t : m.faces)
    for (int v : t) ++start[v + 1];
  for (size_t v = 0; v < m.vertices.size(); ++v) start[v + 1] += start[v];
  faces.resize(3 * nf);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (size_t f = 0; f < nf; ++f)
    for (int v : m.faces[f]) faces[fill[v]++] = static_cast<int>(f);
}

// One slot per (vertex, patch) the corners meet: the fields' per-vertex gradients and the
// fold corners' signs are kept per slot. slot[3 f + i] is face f's corner i's; returns the
// number of slots.
int corner_slots(const TriMesh& m, const Patches& pt, const std::vector<int>& start,
                 const std::vector<int>& faces, std::vector<int>& slot) {
  const size_t nf = m.faces.size();
  slot.assign(3 * nf, -1);
  std::vector<int> slot_patch;
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    const int first = static_cast<int>(slot_patch.size());
    for (int k = start[v]; k < start[v + 1]; ++k) {
      const int f = faces[k];
      int s = first;
      while (s < static_cast<int>(slot_patch.size()) && slot_patch[s] != pt.face_patch[f]) ++s;
      if (s == static_cast<int>(slot_patch.size())) slot_patch.push_back(pt.face_patch[f]);
      for (int i = 0; i < 3; ++i)
        if (m.faces[f][i] == static_cast<int>(v)) slot[3 * f + i] = s;
    }
  }
  return static_cast<int>(slot_patch.size());
}

// A per-vertex field at each face's corners.
std::vector<std::array<double, 3>> corner_values(const TriMesh& m,
                                                 const std::vector<double>& field) {
  std::vector<std::array<double, 3>> out(m.faces.size());
  for (size_t f = 0; f < m.faces.size(); ++f)
    for (int i = 0; i < 3; ++i) out[f][i] = field[m.faces[f][i]];
  return out;
}

// A fold corner has sigma = 0 (h = 0 there too): it takes the sign of its fold for the
// patch (sigma's boundary value, lift.fold_sigma), else, where folds of both signs meet (a
// cusp), the mean sign of its non-fold neighbours in the same patch; one value per vertex
// and patch, so z stays continuous across the patch's triangles, and the interpolated sign
// does not shrink toward the fold (only the square root should).
std::vector<std::array<double, 3>> corner_sigma(const TriMesh& m, const LiftResult& lift,
                                                const Patches& pt, const std::vector<int>& slot,
                                                int slots) {
  const size_t nf = m.faces.size();
  std::vector<std::array<double, 2>> fold_sigma(slots, {0.0, 0.0});  // per slot: sum, count
  for (size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      if (!pt.vertex_on_fold[m.faces[f][i]]) continue;
      auto& acc = fold_sigma[slot[3 * f + i]];
      for (int w : m.faces[f])
        if (!pt.vertex_on_fold[w]) {
          acc[0] += lift.sigma[w];
          acc[1] += 1;
        }
    }
  std::vector<std::array<double, 2>> patch_sigma(pt.count, {0.0, 0.0});
  for (size_t f = 0; f < nf; ++f)
    for (int v : m.faces[f])
      if (!pt.vertex_on_fold[v]) {
        patch_sigma[pt.face_patch[f]][0] += lift.sigma[v];
        patch_sigma[pt.face_patch[f]][1] += 1;
      }
  std::vector<std::array<double, 3>> sigma(nf);
  for (size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int v = m.faces[f][i];
      if (!pt.vertex_on_fold[v]) {
        sigma[f][i] = lift.sigma[v];
        continue;
      }
      const auto& acc = fold_sigma[slot[3 * f + i]];
      const auto& ps = patch_sigma[pt.face_patch[f]];
      sigma[f][i] = acc[1] > 0 ? acc[0] / acc[1] : ps[1] > 0 && ps[0] < 0 ? -1.0 : 1.0;
      // The fold's own sign where it has one: in a patch one or two triangles across (the
      // lip next to a cusp) the neighbours' sigma runs from -1 to +1 within a triangle, and
      // their mean is near 0 or of the wrong sign.
      if (f < lift.fold_sigma.size() && lift.fold_sigma[f][i] != 0)
        sigma[f][i] = lift.fold_sigma[f][i];
    }
  return sigma;
}

// +1 where the patch's triangles turn counter-clockwise in the plane (it faces the viewer).
std::vector<double> patch_signs(const TriMesh& m, const Patches& pt) {
  std::vector<double> turn(pt.count, 0.0);
  for (size_t f = 0; f < m.faces.size(); ++f) {
    const Vec3 &a = m.vertices[m.faces[f][0]], &b = m.vertices[m.faces[f][1]],
               &c = m.vertices[m.faces[f][2]];
    turn[pt.face_patch[f]] += (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  }
  std::vector<double> sign(pt.count);
  for (int p = 0; p < pt.count; ++p) sign[p] = turn[p] < 0 ? -1.0 : 1.0;
  return sign;
}
}  // namespace

LiftSurface::LiftSurface(const TriMesh& m, const LiftResult& lift, const Patches& pt,
                         const EdgeTable& edges, double inflation)
    : mesh_(&m), k_(2.0 * inflation), face_patch_(pt.face_patch) {
  const size_t nf = m.faces.size();
  neighbour_ = patch_neighbours(m, pt, edges);
  faces_around_vertices(m, vertex_face_start_, vertex_faces_);
  std::vector<int> slot;
  const int slots = corner_slots(m, pt, vertex_face_start_, vertex_faces_, slot);
  h_ = quadratic_field(m, pt, edges, slot, slots, corner_values(m, lift.h));
  base_ = quadratic_field(m, pt, edges, slot, slots, corner_values(m, lift.base));
  sigma_ = quadratic_field(m, pt, edges, slot, slots, corner_sigma(m, lift, pt, slot, slots));
  patch_sign_ = patch_signs(m, pt);
  max_walk_ = 64 + static_cast<int>(std::sqrt(static_cast<double>(nf))) * 4;
  frame_.resize(nf);
  for (size_t f = 0; f < nf; ++f) {
    const Vec3 &a = m.vertices[m.faces[f][0]], &b = m.vertices[m.faces[f][1]],
               &c = m.vertices[m.faces[f][2]];
    FaceFrame& fr = frame_[f];
    fr.ax = a[0];
    fr.ay = a[1];
    fr.ux = b[0] - a[0];
    fr.uy = b[1] - a[1];
    fr.vx = c[0] - a[0];
    fr.vy = c[1] - a[1];
    fr.det = fr.ux * fr.vy - fr.uy * fr.vx;
    fr.bary_gradients = bary_gradients(m, static_cast<int>(f));
  }
  fields_.resize(nf);
  for (size_t f = 0; f < nf; ++f) {
    FaceFields& ff = fields_[f];
    const PatchField* field[3] = {&h_, &base_, &sigma_};
    for (int i = 0; i < 3; ++i) {
      ff.x[i] = m.vertices[m.faces[f][i]][0];
      ff.y[i] = m.vertices[m.faces[f][i]][1];
      for (int k = 0; k < 3; ++k) {
        ff.corner[k][i] = field[k]->corner[f][i];
        ff.bubble[k][i] = field[k]->bubble[f][i];
      }
    }
  }
}

std::array<double, 3> LiftSurface::barycentric(int f, Vec2 p) const {
  const FaceFrame& fr = frame_[f];
  if (std::abs(fr.det) < kNonZero) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  const double px = p.x - fr.ax, py = p.y - fr.ay;
  const double s = (px * fr.vy - py * fr.vx) / fr.det, t = (fr.ux * py - fr.uy * px) / fr.det;
  return {1 - s - t, s, t};
}

// PatchField::value and ::gradient for the three fields at once, the same arithmetic in the
// same order (so the same bits), sharing what does not depend on the field.
LiftSurface::Local LiftSurface::local(const SurfacePoint& p) const {
  const FaceFields& ff = fields_[p.face];
  const auto& gb = frame_[p.face].bary_gradients;
  const auto& b = p.bary;
  Local l;
  l.x = 0;
  l.y = 0;
  for (int i = 0; i < 3; ++i) {
    l.x += b[i] * ff.x[i];
    l.y += b[i] * ff.y[i];
  }
  double w[3], px[3], py[3];
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    w[i] = 4 * b[i] * b[j];
    px[i] = b[i] * gb[j].x + b[j] * gb[i].x;
    py[i] = b[i] * gb[j].y + b[j] * gb[i].y;
  }
  double value[3];
  Vec2 grad[3];
  for (int k = 0; k < 3; ++k) {
    const double* c = ff.corner[k];
    const double* u = ff.bubble[k];
    double v = 0, gx = 0, gy = 0;
    for (int i = 0; i < 3; ++i) {
      v += b[i] * c[i] + w[i] * u[i];
      gx = gx + c[i] * gb[i].x + 4 * u[i] * px[i];
      gy = gy + c[i] * gb[i].y + 4 * u[i] * py[i];
    }
    value[k] = v;
    grad[k] = {gx, gy};
  }
  l.h = value[0];
  l.base = value[1];
  l.sigma = value[2];
  l.gh = grad[0];
  l.gbase = grad[1];
  l.gsigma = grad[2];
  return l;
}

Vec3 LiftSurface::position(const Local& l) const {
  return {l.x, l.y, l.base + k_ * l.sigma * std::sqrt(std::max(l.h, 0.0))};
}

LiftSurface::Sample LiftSurface::sample(const SurfacePoint& p) const {
  const Local l = local(p);
  return {position(l), normal(p.face, l)};
}

Vec3 LiftSurface::position(const SurfacePoint& p) const {
  const Tri& t = mesh_->faces[p.face];
  double x = 0, y = 0;
  for (int i = 0; i < 3; ++i) {
    x += p.bary[i] * mesh_->vertices[t[i]][0];
    y += p.bary[i] * mesh_->vertices[t[i]][1];
  }
  const double h = h_.value(p.face, p.bary);
  return {x, y,
          base_.value(p.face, p.bary) +
              k_ * sigma_.value(p.face, p.bary) * std::sqrt(std::max(h, 0.0))};
}

double LiftSurface::interpolate(const std::vector<double>& field, const SurfacePoint& p) const {
  const Tri& t = mesh_->faces[p.face];
  return p.bary[0] * field[t[0]] + p.bary[1] * field[t[1]] + p.bary[2] * field[t[2]];
}

SurfacePoint LiftSurface::locate(const SurfacePoint& from, Vec2 xy, bool* inside) const {
  int f = from.face;
  // A visibility walk; the bound only guards against cycling on degenerate triangles.
  for (int step = 0; step < max_walk_; ++step) {
    const std::array<double, 3> b = barycentric(f, xy);
    int worst = 0;
    for (int i = 1; i < 3; ++i)
      if (b[i] < b[worst]) worst = i;
    if (b[worst] >= -kInsideSlack) {
      if (inside) *inside = true;
      return {f, b};
    }
    // The edge opposite the most negative corner is (worst + 1, worst + 2).
    const int across = neighbour_[f][(worst + 1) % 3];
    if (across < 0) {
      // Blocked by the patch's border: the nearest point of that edge.
      const int i = (worst + 1) % 3, j = (worst + 2) % 3;
      const Vec3 &a = mesh_->vertices[mesh_->faces[f][i]], &c = mesh_->vertices[mesh_->faces[f][j]];
      const Vec2 ab{c[0] - a[0], c[1] - a[1]};
      const double t =
          std::clamp(dot(xy - Vec2{a[0], a[1]}, ab) / std::max(dot(ab, ab), kNonZero), 0.0, 1.0);
      SurfacePoint r{f, {0, 0, 0}};
      r.bary[i] = 1 - t;
      r.bary[j] = t;
      if (inside) *inside = false;
      return r;
    }
    f = across;
  }
  if (inside) *inside = false;
  return from;
}

int LiftSurface::face_at_vertex(int v, int patch) const {
  for (int i = vertex_face_start_[v]; i < vertex_face_start_[v + 1]; ++i)
    if (face_patch_[vertex_faces_[i]] == patch) return vertex_faces_[i];
  return -1;
}

SurfacePoint LiftSurface::at_corner(int face, int corner) const {
  SurfacePoint p{face, {0, 0, 0}};
  p.bary[corner] = 1;
  return p;
}

std::array<double, 2> LiftSurface::slope(int face, const Local& l) const {
  const auto& hc = h_.corner[face];
  const double hmax = std::max({hc[0], hc[1], hc[2]});
  const double sq = std::sqrt(std::max(l.h, kMinRelativeHeight * hmax + kNonZero));
  return {l.gbase.x + k_ * (l.sigma * l.gh.x / (2 * sq) + l.gsigma.x * sq),
          l.gbase.y + k_ * (l.sigma * l.gh.y / (2 * sq) + l.gsigma.y * sq)};
}

SurfacePoint LiftSurface::project(const SurfacePoint& from, const Vec3& goal, bool* inside,
                                  Sample* at) const {
  bool in = false;
  SurfacePoint p = locate(from, {goal[0], goal[1]}, &in);
  for (int it = 0; it < 6 && in; ++it) {
    const Local l = local(p);
    const Vec3 s = position(l);
    const auto [zx, zy] = slope(p.face, l);
    const double r0 = goal[0] - s[0], r1 = goal[1] - s[1], r2 = goal[2] - s[2];
    // Gauss-Newton on |goal - S(x, y)|^2 with J = [1 0; 0 1; zx zy].
    const double a = 1 + zx * zx, b = zx * zy, c = 1 + zy * zy;
    const double g0 = r0 + zx * r2, g1 = r1 + zy * r2;
    const double det = a * c - b * b;
    const double dx = (c * g0 - b * g1) / det, dy = (a * g1 - b * g0) / det;
    // Converged (or no step to take): p is the answer, and its position and normal are known.
    if (!std::isfinite(dx) || !std::isfinite(dy) ||
        dx * dx + dy * dy < kStepTolerance * (1 + goal[0] * goal[0] + goal[1] * goal[1])) {
      if (inside) *inside = true;
      if (at) *at = {s, normal(p.face, l)};
      return p;
    }
    p = locate(p, {s[0] + dx, s[1] + dy}, &in);
  }
  if (inside) *inside = in;
  if (at && in) *at = sample(p);
  return p;
}

Vec3 LiftSurface::normal(const SurfacePoint& p) const { return normal(p.face, local(p)); }

Vec3 LiftSurface::normal(int face, const Local& at) const {
  const auto [zx, zy] = slope(face, at);
  const double sgn = patch_sign_[face_patch_[face]];
  const double l = std::sqrt(1 + zx * zx + zy * zy);
  if (!std::isfinite(l)) {  // on a fold: the slope is infinite, the normal horizontal
    const double m = std::hypot(zx, zy);
    return std::isfinite(m) && m > 0 ? Vec3{-sgn * zx / m, -sgn * zy / m, 0} : Vec3{0, 0, sgn};
  }
  return {-sgn * zx / l, -sgn * zy / l, sgn / l};
}

}  // namespace smoothsketch::surface
