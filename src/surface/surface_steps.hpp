// SPDX-License-Identifier: GPL-3.0-or-later
// The surface stage's steps as separate functions (tests call them one by one).
#pragma once
#include <vector>

#include "smoothsketch/deadline.hpp"
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/geometry.hpp"

namespace smoothsketch::surface {

// Undirected edges of a triangle mesh with their (one or two) faces.
struct EdgeTable {
  std::vector<std::array<int, 2>> edges;       // (a, b), a < b
  std::vector<std::array<int, 2>> edge_faces;  // second = -1 on a boundary
  std::vector<std::array<int, 3>> face_edges;  // edge index of (f0,f1), (f1,f2), (f2,f0)
};
EdgeTable edge_table(const TriMesh& mesh);

// Cotangent of the corner at a between b and c over the planar (x, y) geometry, clamped
// positive: a Laplacian of these weights is an M-matrix (maximum principle, no wiggles from
// obtuse triangles).
double planar_cot(const Vec3& a, const Vec3& b, const Vec3& c);
// Area of the triangle abc over the planar (x, y) geometry.
double planar_area(const Vec3& a, const Vec3& b, const Vec3& c);

// Planar cotangent weights per edge (half the cotangents of the corners opposite it) and
// lumped planar areas per vertex (a third of each face's), unclamped.
struct PlanarWeights {
  std::vector<double> w;     // per edge
  std::vector<double> mass;  // per vertex
};
PlanarWeights planar_weights(const TriMesh& mesh, const EdgeTable& edges);

// Folds (contour generators) cut the embedding into patches of one facing each.
struct Patches {
  std::vector<int> face_patch;       // patch of each face
  std::vector<bool> edge_is_fold;    // per EdgeTable edge
  std::vector<bool> vertex_on_fold;  // touches a fold edge
  int count = 0;
};
// A fold edge joins two faces whose panels have opposite sheet parity.
Patches fold_patches(const Embedding& embedding, const EdgeTable& edges);

// z only: x, y stay on their sites. Solves -Lap h = 1 (h = 0 on folds) and a harmonic sign
// field per patch (+1 where the patch is the front sheet of its fold, -1 where it is behind),
// then z = base + k sigma sqrt(h) with k = 2 * inflation (a disc becomes a sphere) and a
// smooth base that keeps every stack in order: front sheet >= back sheet + gap.
struct LiftOptions {
  double inflation = 1.0;
  double gap = 0.02;            // between sheets of one stack that do not share a fold
  int max_rounds = 30;          // ordering rounds; stops earlier when no order is violated
  bool inflation_only = false;  // skip the depth order: z = k sigma sqrt(h)
};
struct LiftResult {
  TriMesh mesh;
  std::vector<double> height;          // per vertex: k sigma sqrt(h), the inflation term
  std::vector<double> h, sigma, base;  // per vertex (h = 0 and sigma = 0 on folds)
  // Per face corner on a fold: sigma's boundary value there for the face's patch (+1 front
  // sheet of the fold, -1 back, the mean where folds of both kinds meet); 0 off folds.
  std::vector<std::array<double, 3>> fold_sigma;
  double max_order_violation = 0;  // after the last round (0 = every stack in order)
  int rounds = 0;
};
LiftResult lift_embedding(const Embedding& embedding, const EdgeTable& edges,
                          const Patches& patches, const LiftOptions& options = {});

// Fallback order for drawings the smooth order solve cannot satisfy: base = base_scale x the
// embedding's depths (always a valid order). With smoothing_iterations > 0 that base is first
// relaxed (umbrella steps, each followed by pushing out-of-order pairs apart) and kept with the
// full inflation when every pair ends in order; otherwise the inflation is scaled down per
// vertex only where it would break the embedding's order (order_by_embedding.cpp). Never
// leaves a stack out of order.
LiftResult lift_by_embedding_order(const Embedding& embedding, const EdgeTable& edges,
                                   const LiftResult& lift, double base_scale, double gap,
                                   int max_rounds = 60, int smoothing_iterations = 0);
// The same with the base relaxation chosen: umbrella steps as above, or (thin_plate) the
// smoothest base that keeps the order: a thin-plate (bi-Laplacian) solve with a weak pull
// toward the scaled embedding depths, under every pair's order as an inequality (an
// active-set loop, thin_plate_base.hpp). Creases where a front sheet drapes over a body
// behind it become smooth bends. The order guarantee is the same.
struct EmbeddingOrderOptions {
  int max_rounds = 60;           // alpha rounds of the fallback
  int smoothing_iterations = 0;  // umbrella steps (when !thin_plate)
  bool thin_plate = false;
  double pull_length = 0.5;   // features of the embedding depths larger than this survive
  int thin_plate_rounds = 8;  // active-set rounds, one factorization each
};
LiftResult lift_by_embedding_order(const Embedding& embedding, const EdgeTable& edges,
                                   const LiftResult& lift, double base_scale, double gap,
                                   const EmbeddingOrderOptions& options);

// Radius of curvature of the lift at each vertex, from the turn of the vertex normals along
// its edges (the largest turn per unit length over the 1-ring); infinite on and next to folds,
// where the lift's square-root rim is not sampled finely enough to say (the fold parabola
// there is handled in face_targets). Catches what the patch radius misses: narrow bands
// between a hole and the outline, saddles, a lip over a body.
std::vector<double> curvature_radius(const TriMesh& lift, const EdgeTable& edges,
                                     const Patches& patches);

// |grad f| over a triangle's planar (x, y) geometry (0 on a degenerate one).
double planar_gradient_norm(const TriMesh& mesh, const Tri& tri, const std::vector<double>& f);
// Per face: the half-width of the strip whose inflation field (-Lap h = 1, 0 on both of its
// folds: h = (r^2 - d^2) / 2 at distance d from its middle) has the face's mean h and
// gradient, r = sqrt(2 h + |grad h|^2). Across a band it is the band's own half-width, from
// fold to middle; on a disc of radius R, R / sqrt 2 at the centre down to R / 2 at the rim.
std::vector<double> strip_radius(const TriMesh& mesh, const std::vector<double>& h);

// Per vertex: which coordinates may move (visible fold vertices: z only), and which vertices lie on
// folds (the smoothing steps balance a fold vertex between its two sheets; empty: none).
struct MoveMask {
  std::vector<std::array<bool, 3>> free;
  std::vector<bool> fold;
  static MoveMask all(size_t n) {
    return {std::vector<std::array<bool, 3>>(n, {true, true, true}), {}};
  }
  bool on_fold(size_t v) const { return v < fold.size() && fold[v]; }
};

// Per vertex of `remeshed` (a remeshed copy of `lifted`, the embedding's mesh with some z):
// true on hidden folds, the contours the completion guessed behind a sheet. Visible folds
// are the drawing; hidden ones are no constraint (the paper holds only the visible contour).
std::vector<bool> hidden_fold_vertices(const Embedding& embedding, const EdgeTable& edges,
                                       const Patches& patches, const TriMesh& lifted,
                                       const TriMesh& remeshed,
                                       const std::vector<bool>& remeshed_on_fold);
// Visible fold vertices move in z only, hidden ones (`hidden`, may be empty) and the rest
// freely; every fold vertex is a fold for the neighbour average.
MoveMask folds_z_only(const std::vector<bool>& on_fold, const std::vector<bool>& hidden);

// The neighbour average the smoothing steps pull each vertex toward, row by row (CSR):
// uniform over the neighbours, except at a fold vertex (`mask.fold`), whose neighbours
// off the fold form two sheets, one above it in z and one below (a fold is where the surface
// turns back; sides taken from `mesh` as given). Each sheet weighs as much as one neighbour
// along the fold, however many vertices it has there: with the uniform average, a fold
// vertex with three neighbours in front and one behind is pulled toward the front sheet,
// and the outline zigzags in depth wherever the remesh left the fans unbalanced.
struct NeighbourAverage {
  std::vector<int> start;  // row v is [start[v], start[v + 1])
  std::vector<int> neighbour;
  std::vector<double> weight;  // each row sums to 1 (empty row: an isolated vertex)
  std::vector<int> degree;
};
NeighbourAverage neighbour_average(const TriMesh& mesh, const EdgeTable& edges,
                                   const MoveMask& mask);

// Each vertex's neighbours from the faces alone, CSR (row v is [start[v], start[v + 1])): each
// face gives a corner its successor, so a closed oriented mesh lists every neighbour once.
struct VertexNeighbours {
  std::vector<int> start, neighbour;
};
VertexNeighbours vertex_neighbours(const TriMesh& mesh);

// Taubin lambda/mu smoothing (1995) on the uniform (umbrella) graph Laplacian.
void taubin_smooth(TriMesh& mesh, const MoveMask& mask, int iterations = 10, double lambda = 0.5,
                   double mu = -0.53);
// The same over a neighbour average built once (and shared with the steps after it).
void taubin_smooth(TriMesh& mesh, const MoveMask& mask, const NeighbourAverage& avg, int iterations,
                   double lambda = 0.5, double mu = -0.53);

// Taubin 2001 anisotropic smoothing: face normals filtered by lambda/mu over face neighbours,
// then vertices fitted to the new normals in least squares (gradient steps on the normal
// energy), `iterations` outer rounds.
void anisotropic_smooth(TriMesh& mesh, const MoveMask& mask, int iterations = 3);

// Mass-spring inflation (paper section 6): length springs pull edges shorter, pressure
// springs push each triangle along its normal proportionally to its area. Explicit damped
// relaxation until the largest step is below tol * mean edge length or max_steps.
struct InflateOptions {
  double pressure = 1.0;  // pressure / spring stiffness ratio, in the normalized frame
  double step = 0.1;      // fraction of the mean edge length moved per step at most
  double tol = 1e-3;
  int max_steps = 200;
  bool gas_law = false;  // pressure x volume held constant (a stable balance; see inflate.cpp)
  bool keep_outline =
      false;          // x, y moves scaled by |n_z|, so side-facing parts stay over the outline
  Deadline deadline;  // checked every step (a step is a pass over the whole mesh)
};
int mass_spring_inflate(TriMesh& mesh, const MoveMask& mask, const InflateOptions& options = {});
int mass_spring_inflate(TriMesh& mesh, const MoveMask& mask, const NeighbourAverage& avg,
                        const InflateOptions& options);
// The pressure at which `mesh` is in equilibrium on average: the springs' pull along the
// vertex normals, summed over movable vertices, balanced by the pressure's push. Relaxing at
// that pressure keeps the overall size and evens out curvature (flat parts swell, creases
// relax), with no constant tied to the drawing's size or mesh density.
double equilibrium_pressure(const TriMesh& mesh, const MoveMask& mask, bool keep_outline = false);
double equilibrium_pressure(const TriMesh& mesh, const MoveMask& mask, const NeighbourAverage& avg,
                            bool keep_outline);

// Where `m` intersects itself, the vertices of the intersecting faces and (round r) r + 1
// rings around them take their positions in `safe` (same connectivity, embedded), up to 4
// rounds: true once nothing intersects; false past that or for a non-local tangle.
bool revert_where_intersecting(TriMesh& m, const TriMesh& safe, int& reverted,
                               const Deadline& deadline = {});

// One level of Loop subdivision (1-to-4) of a closed mesh cut into patches by its folds:
// Loop's rules off the folds; fold vertices keep x, y over the drawing (a new one at its
// edge's midpoint) and take z by the crease rule; the shift that puts a fold back fades over
// `fade_rings` rings into its sheets. `linear` is the same connectivity with every new vertex
// at its edge's midpoint in `safe` (same faces as `mesh`; default `mesh`): that mesh's very
// geometry, so embedded when it was (the fallback where the subdivided mesh intersects).
// Moves the vertices within `rings` rings of `source` in x, y by the shift of their
// neighbours one ring nearer, fading linearly to zero past the last ring (the `source`
// vertices themselves are already in place; only their `shift` is read).
void fade_shift(TriMesh& mesh, const std::vector<bool>& source, std::vector<Vec3> shift, int rings);
struct Subdivision {
  TriMesh mesh;
  TriMesh linear;
  std::vector<int> face_patch;
  std::vector<bool> vertex_on_fold;
};
Subdivision loop_subdivide(const TriMesh& mesh, const std::vector<int>& face_patch,
                           int fade_rings = 4, const TriMesh* safe = nullptr);

// The smooth surface the remesher projects onto: the lift's triangles with those touching a
// fold split 1-to-4 `levels` times, h / sigma / base interpolated linearly and z recomputed
// as base + k sigma sqrt(h), so the fold's vertical tangent is resolved (a triangle soup:
// cracks between split and unsplit triangles are harmless for closest-point projection).
struct Reference {
  std::vector<std::array<Vec3, 3>> triangles;
  std::vector<int> patch;
};
Reference fold_refined_reference(const TriMesh& lifted, const LiftResult& lift,
                                 const Patches& patches, double inflation, int levels = 4);

// CGAL isotropic remeshing (Kobbelt et al. 2000 style) at a target edge length; faces keep
// their patch (patch borders are preserved and each vertex is projected onto its own patch),
// fold edges are constrained (split, never flipped) and fold vertices never move.
struct RemeshResult {
  TriMesh mesh;
  std::vector<int> face_patch;
  std::vector<bool> vertex_on_fold;
};
RemeshResult isotropic_remesh(const TriMesh& mesh, const std::vector<int>& face_patch,
                              const std::vector<bool>& edge_is_fold, const EdgeTable& edges,
                              double target_edge, int iterations = 3,
                              const Reference* reference = nullptr);
// The same with a target edge length per face of the input (rounded to steps of sqrt 2; at
// most 64 times finer than the largest).
RemeshResult isotropic_remesh(const TriMesh& mesh, const std::vector<int>& face_patch,
                              const std::vector<bool>& edge_is_fold, const EdgeTable& edges,
                              const std::vector<double>& face_target, int iterations = 3,
                              const Reference* reference = nullptr);

}  // namespace smoothsketch::surface
