// SPDX-License-Identifier: GPL-3.0-or-later
// The fit report as JSON, in the independent checker's sections, for `eval --json` and for the
// run report's "fit" of both apps.
#include <chrono>
#include <exception>

#include "smoothsketch/eval.hpp"

namespace smoothsketch {

namespace {
nlohmann::json distance_json(const DistanceStats& d) {
  if (!d.valid)
    return {{"mean", nullptr}, {"p95", nullptr}, {"max", nullptr}, {"within_1pct", 0.0}};
  return {{"mean", d.mean}, {"p95", d.p95}, {"max", d.max}, {"within_1pct", d.within_1pct}};
}
}  // namespace

nlohmann::json fit_report_json(const FitReport& report) {
  const MeshTopology& t = report.topology;
  nlohmann::json j;
  j["validity"] = {{"vertices", t.vertices},
                   {"faces", t.faces},
                   {"edges", t.edges},
                   {"boundary_edges", t.boundary_edges},
                   {"nonmanifold_edges", t.nonmanifold_edges},
                   {"inconsistently_oriented_edges", t.misoriented_edges},
                   {"closed", t.closed()},
                   {"edge_manifold", t.edge_manifold()},
                   {"consistently_oriented", t.oriented()},
                   {"signed_volume", t.signed_volume},
                   {"outward_normals", t.signed_volume > 0},
                   {"components", t.components},
                   {"genus", t.genus}};
  j["self_intersections"] = {{"intersecting_pairs", report.self_intersections}};
  j["silhouette"] = {{"iou", report.iou},
                     {"mesh_outside_drawing_frac", report.mesh_outside_drawing},
                     {"drawing_uncovered_frac", report.drawing_uncovered},
                     {"raster", {report.raster_w, report.raster_h}},
                     {"outer_region_covered", report.outer_region_covered}};
  j["contours"] = {{"contour_edges", report.contour_edges},
                   {"drawing_to_mesh", distance_json(report.drawing_to_mesh)},
                   {"mesh_to_drawing", distance_json(report.mesh_to_drawing)},
                   {"visible_length_ratio", report.visible_length_ratio}};
  j["quality"] = {
      {"dihedral_deg",
       {{"median", report.dihedral_median},
        {"p95", report.dihedral_p95},
        {"p99", report.dihedral_p99},
        {"max", report.dihedral_max},
        {"frac_gt_30", report.dihedral_frac_gt_30}}},
      {"min_angle_deg", {{"median", report.min_angle_median}, {"p5", report.min_angle_p5}}},
      {"z_extent", report.z_extent},
      {"inscribed_radius", report.inscribed_radius},
      {"roundness", report.roundness}};
  j["sketch_info"] = {{"tjunctions", report.tjunctions},
                      {"cusps", report.cusps},
                      {"bbox_diagonal", report.diagonal}};
  return j;
}

nlohmann::json run_fit_json(const PreparedSketch& prepared, const TriMesh& mesh,
                            const EvalOptions& options) {
  if (mesh.faces.empty()) return {{"error", "the mesh has no faces"}};
  // Extreme coordinates (near 1e308) can defeat the rasterizer: the mesh still counts, the
  // figures say why they are missing.
  try {
    const auto start = std::chrono::steady_clock::now();
    nlohmann::json j = fit_report_json(evaluate_fit(drawing_as_used(prepared), mesh, options));
    j["ms"] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return j;
  } catch (const std::exception& e) {
    return {{"error", e.what()}};
  }
}

}  // namespace smoothsketch
