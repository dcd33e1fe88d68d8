// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 5: from the topological embedding to a smooth, inflated, embedded surface.
#pragma once
#include <map>
#include <string>

#include "smoothsketch/deadline.hpp"
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/geometry.hpp"

namespace smoothsketch {

// Which remesher puts the surface's triangles on the lift: our adaptive one (the default: a
// graded sizing field from the lift's curvature, vertices placed on the lift's analytic form),
// or CGAL's isotropic remeshing (the paper's tool, zone by zone, projecting onto a refined copy
// of the lift).
enum class Remesher { Cgal, Adaptive };

// Which chain makes the surface: ours (the default: a lift with the depth order built in,
// remeshed onto it, smoothed, kept embedded) or the paper's own (section 6: the topological
// embedding remeshed, Taubin-smoothed and inflated by mass springs at a constant pressure;
// it may intersect itself, as the paper's did).
enum class SurfaceMethod { Smooth, Paper };

struct SurfaceOptions;
// The triangle density the stages work at: the resolution option, scaled for the remesher.
// The adaptive remesher grades its field (local curvature, corner zones) where CGAL's has one
// target per zone, so it reaches the same dihedral angles with targets 1 / 0.7 as long
// (measured on the corpus: every drawing within the angle bar at 0.7, as CGAL at 1).
double mesh_density(const SurfaceOptions& options);
// The density the embedding and the lift are built at: mesh_density, never below the default
// resolution's. A coarser resolution meshes the same shape coarser; built on a coarser
// embedding with wider stack gaps, the lift's depths themselves swell (torus_sphere at 0.5).
double lift_density(const SurfaceOptions& options);

struct SurfaceOptions {
  double resolution = 1.0;  // > 1 finer
  double inflation = 1.0;   // 1 = round (a circle becomes a sphere)
  double smoothing = 1.0;   // 0 = none
  // The paper's mass-spring inflation after Taubin smoothing, at the pressure that balances the
  // mesh as it is (so it evens out curvature rather than grows): at most this many damped
  // steps, fewer once the largest move is below 1e-3 mean edge lengths (0 = off).
  int spring_steps =
      15;  // 15: the subdivision after smooths too (30 measured no better on the corpus)
  int anisotropic_iterations = 0;  // optional Taubin 2001 polish (0 = off)
  // Remeshed faces (estimated, x resolution^2) past which every target edge grows alike, so a
  // big, detailed drawing stays inside the time limit (40000: about 1.5 s on one core).
  double face_budget = 40000;
  Remesher remesher = Remesher::Adaptive;
  SurfaceMethod method = SurfaceMethod::Smooth;
  // Loop subdivision levels after smoothing (each: 4x the faces, angles between faces about
  // halved). The stages before work at half the density per level (see mesh_density).
  int subdivisions = 1;
  Deadline deadline;  // polled between steps (the pipeline sets its own)
};

// What the stage did, for reports and benchmarks.
struct SurfaceReport {
  std::map<std::string, double> stage_ms;  // order, reference, remesh, smooth, check
  int patches = 0;
  int order_rounds = 0;
  int spring_steps = 0;  // mass-spring inflation steps taken
  int remesh_splits = 0, remesh_collapses = 0, remesh_flips = 0;  // adaptive remesher only
  double max_order_violation = 0;
  int self_intersections = 0;  // in the returned mesh
  int reverted_vertices =
      0;  // put back to their remeshed positions where smoothing made the mesh intersect
  bool fell_back = false;      // a later step self-intersected; an earlier state was returned
  bool remesh_failed = false;  // remeshing threw or changed the topology; the lift was returned
  bool used_embedding_order = false;  // depth order from the embedding (cusp / T drawings)
};

TriMesh smooth_surface(const Embedding& embedding, const SurfaceOptions& options = {});
TriMesh smooth_surface(const Embedding& embedding, const SurfaceOptions& options,
                       SurfaceReport* report);

}  // namespace smoothsketch
