// SPDX-License-Identifier: GPL-3.0-or-later
// The fit report: how well a mesh matches the drawing it was made from (`smoothsketch eval`,
// `mesh --report`). Rules in docs/pipeline.md, "Fit report".
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "smoothsketch/geometry.hpp"
#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {

struct DistanceStats {
  double mean = 0, p95 = 0, max = 0, within_1pct = 0;  // fractions of the drawing's diagonal
  bool valid = false;                                  // false when one side has no samples
};

struct FitReport {
  MeshTopology topology;
  int self_intersections = -1;  // intersecting face pairs (-1: mesh not testable)
  // Silhouette: drawing region vs projected mesh, rasterized at `raster` px.
  double iou = 0, mesh_outside_drawing = 0, drawing_uncovered = 0;
  int raster_w = 0, raster_h = 0;
  bool outer_region_covered = false;  // outermost stroke clockwise: an invalid drawing
  // Visible contours, both ways.
  DistanceStats drawing_to_mesh, mesh_to_drawing;
  double visible_length_ratio = 0;
  int contour_edges = 0;
  // Quality.
  double dihedral_median = 0, dihedral_p95 = 0, dihedral_p99 = 0, dihedral_max = 0,
         dihedral_frac_gt_30 = 0;
  double min_angle_median = 0, min_angle_p5 = 0;
  double z_extent = 0, inscribed_radius = 0, roundness = 0;
  int tjunctions = 0, cusps = 0;
  double diagonal = 0;  // the drawing's bounding-box diagonal (drawing units)
};

struct EvalOptions {
  int raster = 768;  // pixels on the long side
  bool self_intersections = true;
};

// strokes: screen coordinates (y down) as in the sketch file; mesh: output frame (x, -y_s, z).
FitReport evaluate_fit(const Sketch& sketch, const TriMesh& mesh, const EvalOptions& options = {});
// Reads a sketch the way the checker does: the stroke JSON format (no preprocessing), or SVG
// through the sketch reader.
Sketch load_sketch_for_eval(const std::string& path);
// The report in the independent checker's sections (validity, self_intersections, silhouette,
// contours, quality, sketch_info): `eval --json`.
nlohmann::json fit_report_json(const FitReport& report);
// The run report's "fit", the same in `mesh --report` and the web API: the fit report of a run's
// mesh against the drawing as used (joined, re-oriented) and the milliseconds it took ("ms"), or
// {"error": why} when the mesh cannot be measured.
nlohmann::json run_fit_json(const PreparedSketch& prepared, const TriMesh& mesh,
                            const EvalOptions& options = {});

// Renders the mesh shaded: the front view (strokes overlaid in red when given) and an oblique
// view, side by side, into a PNG file. `panel` is each view's size in pixels.
void render_png(const TriMesh& mesh, const Sketch* sketch, const std::string& path,
                int panel = 512);

}  // namespace smoothsketch
