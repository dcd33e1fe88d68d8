// SPDX-License-Identifier: GPL-3.0-or-later
// `smoothsketch eval SKETCH MESH`: the fit report (same rules as the independent checker).
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/run_guarded.hpp"
#include "smoothsketch/eval.hpp"
#include "smoothsketch/mesh_io.hpp"

namespace smoothsketch::cli {

namespace {
struct EvalArgs {
  std::string sketch, mesh, json;
  bool check = false;
  double min_iou = 0.95, max_contour = 0.02, max_dihedral_p99 = -1;
  int max_selfx = 0, genus = -1, components = -1, raster = 768;
};

void print_summary(const FitReport& r) {
  const MeshTopology& t = r.topology;
  std::printf("mesh: %d vertices, %d faces, closed %s, manifold %s, oriented %s, outward %s\n",
              t.vertices, t.faces, t.closed() ? "yes" : "no", t.edge_manifold() ? "yes" : "no",
              t.oriented() ? "yes" : "no", t.signed_volume > 0 ? "yes" : "no");
  std::printf("topology: %d components, genus %d; self-intersecting pairs %d\n", t.components,
              t.genus, r.self_intersections);
  std::printf("silhouette IoU %.4f (mesh outside drawing %.4f, drawing uncovered %.4f)\n", r.iou,
              r.mesh_outside_drawing, r.drawing_uncovered);
  auto d = [](const char* name, const DistanceStats& s) {
    if (!s.valid)
      std::printf("%s: no samples\n", name);
    else
      std::printf("%s: mean %.5f p95 %.5f max %.5f (of the diagonal)\n", name, s.mean, s.p95,
                  s.max);
  };
  d("contour drawing->mesh", r.drawing_to_mesh);
  d("contour mesh->drawing", r.mesh_to_drawing);
  std::printf(
      "dihedral median %.2f p95 %.2f p99 %.2f max %.2f deg; min angle median %.1f p5 %.1f deg\n",
      r.dihedral_median, r.dihedral_p95, r.dihedral_p99, r.dihedral_max, r.min_angle_median,
      r.min_angle_p5);
  std::printf("roundness %.3f (depth %.4g over inscribed diameter %.4g)\n", r.roundness, r.z_extent,
              2 * r.inscribed_radius);
}

// The checks `--check` turns on; prints each failure.
bool passes(const FitReport& r, const EvalArgs& a) {
  bool ok = true;
  auto fail = [&](const std::string& m) {
    std::cerr << "check failed: " << m << "\n";
    ok = false;
  };
  const MeshTopology& t = r.topology;
  if (!t.closed()) fail("the mesh is not closed");
  if (!t.edge_manifold()) fail("the mesh is not edge-manifold");
  if (!t.oriented()) fail("the mesh is not consistently oriented");
  if (!(t.signed_volume > 0)) fail("the mesh is not outward oriented");
  if (r.iou < a.min_iou)
    fail("silhouette IoU " + std::to_string(r.iou) + " < " + std::to_string(a.min_iou));
  for (const auto* s : {&r.drawing_to_mesh, &r.mesh_to_drawing})
    if (!s->valid || s->p95 > a.max_contour)
      fail("contour distance p95 above " + std::to_string(a.max_contour));
  if (r.self_intersections < 0 || r.self_intersections > a.max_selfx)
    fail(std::to_string(r.self_intersections) + " self-intersecting pairs");
  if (a.genus >= 0 && t.genus != a.genus)
    fail("genus " + std::to_string(t.genus) + " != " + std::to_string(a.genus));
  if (a.components >= 0 && t.components != a.components)
    fail(std::to_string(t.components) + " components, expected " + std::to_string(a.components));
  if (a.max_dihedral_p99 >= 0 && r.dihedral_p99 > a.max_dihedral_p99)
    fail("dihedral p99 " + std::to_string(r.dihedral_p99) + " > " +
         std::to_string(a.max_dihedral_p99));
  return ok;
}
}  // namespace

void add_eval_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Fit report of a mesh against its drawing (IoU, contour distance, quality)");
  cmd->add_option("sketch", a->sketch, "The drawing (.json or .svg)")->required();
  cmd->add_option("mesh", a->mesh, "The mesh (.obj or .ply)")->required();
  cmd->add_option("--json", a->json, "Write the report as JSON");
  cmd->add_flag("--check", a->check,
                "Exit 1 unless closed, manifold, outward, and the thresholds hold");
  cmd->add_option("--min-iou", a->min_iou, "With --check: lowest silhouette IoU (0.95)");
  cmd->add_option("--max-contour", a->max_contour,
                  "With --check: highest contour distance p95, both ways (0.02)");
  cmd->add_option("--max-selfx", a->max_selfx, "With --check: most self-intersecting pairs (0)");
  cmd->add_option("--genus", a->genus, "With --check: expected genus");
  cmd->add_option("--components", a->components, "With --check: expected components");
  cmd->add_option("--max-dihedral-p99", a->max_dihedral_p99,
                  "With --check: highest dihedral p99 in degrees");
  cmd->add_option("--raster", a->raster, "Raster size for the silhouette (768)")
      ->check(CLI::Range(64, 8192));
  cmd->callback([&action, a] {
    action = [a] {
      return run_guarded([&] {
        const Sketch sketch = load_sketch_for_eval(a->sketch);
        const TriMesh mesh = read_mesh(a->mesh);
        EvalOptions o;
        o.raster = a->raster;
        const FitReport r = evaluate_fit(sketch, mesh, o);
        print_summary(r);
        if (!a->json.empty()) write_file_atomically(a->json, fit_report_json(r).dump(2) + "\n");
        return a->check && !passes(r, *a) ? int(kFailure) : int(kOk);
      });
    };
  });
}

}  // namespace smoothsketch::cli
