// SPDX-License-Identifier: GPL-3.0-or-later
// The smooth lift as a function over the embedding's triangles, for the remesher to put its
// vertices on. A point of patch P is (triangle of P, barycentric coordinates); its position is
// x, y interpolated and z = base + k sigma sqrt(h) with base, sigma and h interpolated, so the
// fold's vertical tangent is exact rather than a chord (k = 2 x inflation, as in the lift).
// The fields (h, base, sigma) are not interpolated linearly but quadratically: each edge's
// midpoint is corrected by (g_i - g_j).(x_j - x_i) / 8 from per-vertex gradients (one per
// patch). A linear field's gradient jumps between triangles; near a fold z grows like sqrt(h)
// and stacked sheets ramp steeply in base, which turns those jumps into visible creases
// spaced like the embedding's triangles.
// Points move by walking across the patch's triangles (never across a fold), so a patch that
// overlaps itself in the drawing's plane is still followed correctly.
#pragma once
#include <array>
#include <vector>

#include "smoothsketch/geometry.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

struct SurfacePoint {
  int face = -1;                 // triangle of the embedding
  std::array<double, 3> bary{};  // in that triangle
};

// A field over the embedding's triangles: values at the face corners (a corner may differ per
// patch) and a quadratic correction per face edge (zero along folds).
struct PatchField {
  std::vector<std::array<double, 3>> corner, bubble;
  double value(int face, const std::array<double, 3>& bary) const;
  Vec2 gradient(int face, const std::array<double, 3>& bary,
                const std::array<Vec2, 3>& bary_gradients) const;
};

class LiftSurface {
 public:
  LiftSurface(const TriMesh& embedding_mesh, const LiftResult& lift, const Patches& patches,
              const EdgeTable& edges, double inflation);

  struct Sample {
    Vec3 position, normal;
  };

  Vec3 position(const SurfacePoint& p) const;
  // Position and normal together (the remesher's every new point needs both).
  Sample sample(const SurfacePoint& p) const;
  // Interpolates a per-vertex field of the embedding at p.
  double interpolate(const std::vector<double>& field, const SurfacePoint& p) const;
  // The point over (x, y) reached by walking from `from` inside its patch. `inside` is false
  // when a fold (the patch's border) was in the way; the point is then the nearest one on
  // that border triangle.
  SurfacePoint locate(const SurfacePoint& from, Vec2 xy, bool* inside) const;
  // The point of the patch nearest to `goal` in 3D (Gauss-Newton over (x, y), starting above
  // the goal): where the lift is steep, next to a fold, the point straight below the goal can
  // be far from it. `inside` as for locate; `at`, when given, receives the point's position
  // and normal when inside.
  SurfacePoint project(const SurfacePoint& from, const Vec3& goal, bool* inside,
                       Sample* at = nullptr) const;
  // The lift's unit normal at p, pointing out of the body (the patch's triangles turn
  // counter-clockwise in the plane where it faces the viewer). Horizontal on a fold.
  Vec3 normal(const SurfacePoint& p) const;
  // A triangle of `patch` with the embedding vertex v as a corner, or -1.
  int face_at_vertex(int v, int patch) const;
  SurfacePoint at_corner(int face, int corner) const;

  int patch(int face) const { return face_patch_[face]; }
  const TriMesh& mesh() const { return *mesh_; }

 private:
  // The fields and their gradients at p, each evaluated once.
  struct Local {
    double x, y, h, base, sigma;
    Vec2 gh, gbase, gsigma;
  };
  Local local(const SurfacePoint& p) const;
  Vec3 position(const Local& l) const;
  // dz/dx, dz/dy at p (h kept off zero: the slope is infinite on the fold itself).
  std::array<double, 2> slope(const SurfacePoint& p) const { return slope(p.face, local(p)); }
  std::array<double, 2> slope(int face, const Local& l) const;
  Vec3 normal(int face, const Local& l) const;
  std::array<double, 3> barycentric(int face, Vec2 xy) const;
  // Per face: corner 0's (x, y), the edges to corners 1 and 2, their determinant and the
  // barycentric coordinates' gradients (walks and slopes need them at every step).
  struct FaceFrame {
    double ax, ay, ux, uy, vx, vy, det;
    std::array<Vec2, 3> bary_gradients;
  };
  std::vector<FaceFrame> frame_;
  // Per face, next to each other for local(): the corners' (x, y) and the three fields'
  // corner values and edge corrections (copies of h_, base_ and sigma_).
  struct FaceFields {
    double x[3], y[3];
    double corner[3][3], bubble[3][3];  // [field: h, base, sigma][corner or edge]
  };
  std::vector<FaceFields> fields_;
  int max_walk_ = 0;  // steps of a walk (only guards against cycling on degenerate triangles)
  const TriMesh* mesh_;
  double k_;
  std::vector<int> face_patch_;
  std::vector<double> patch_sign_;             // +1 where the patch faces the viewer
  std::vector<std::array<int, 3>> neighbour_;  // across edge (i, i + 1) inside the patch, else -1
  PatchField h_, base_, sigma_;  // sigma: fold corners take the patch's sign near them
  std::vector<int> vertex_face_start_, vertex_faces_;  // faces around each vertex (CSR)
};

}  // namespace smoothsketch::surface
