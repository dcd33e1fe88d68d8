// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothsketch/run_report.hpp"

#include <algorithm>

#include "smoothsketch/mesh_topology.hpp"

namespace smoothsketch {

namespace {
nlohmann::json surface_json(const SurfaceReport& s) {
  return {
      {"step_ms", s.stage_ms},
      {"patches", s.patches},
      {"depth_order", s.used_embedding_order ? "embedding" : "smooth solve"},
      {"order_rounds", s.order_rounds},
      {"max_order_violation", s.max_order_violation},
      {"spring_steps", s.spring_steps},
      {"remesh_operations",
       {{"splits", s.remesh_splits}, {"collapses", s.remesh_collapses}, {"flips", s.remesh_flips}}},
      {"fell_back", s.fell_back},
      {"remesh_failed", s.remesh_failed},
      {"self_intersections", s.self_intersections},
      {"reverted_vertices", s.reverted_vertices}};
}
}  // namespace

nlohmann::json run_report_json(const PipelineResult& result, const PipelineOptions& options) {
  const MeshTopology t = mesh_topology(result.mesh);
  int tjunctions = 0, cusps = 0;
  for (const Endpoint& e : result.prepared.endpoints)
    (e.kind == EndpointKind::TJunction ? tjunctions : cusps)++;
  double total_ms = 0;
  for (const auto& [stage, ms] : result.stage_ms) total_ms += ms;
  const StrokeChanges changes = stroke_changes(result.prepared);
  nlohmann::json j = {{"vertices", t.vertices},
                      {"faces", t.faces},
                      {"edges", t.edges},
                      {"components", t.components},
                      {"euler_characteristic", t.euler_characteristic},
                      {"genus", t.genus},
                      {"closed", t.closed()},
                      {"edge_manifold", t.edge_manifold()},
                      {"oriented", t.oriented()},
                      {"signed_volume", t.signed_volume},
                      {"strokes", result.prepared.strokes.size()},
                      {"endpoints", result.prepared.endpoints.size()},
                      {"reversed_strokes", changes.reversed},
                      {"joined_strokes", changes.joined},
                      {"tjunctions", tjunctions},
                      {"cusps", cusps},
                      {"panels", result.panels.panels.size()},
                      {"clusters", result.panels.clusters.size()},
                      {"complex_euler_characteristic", result.panels.euler_characteristic},
                      {"complex_genus", result.panels.genus},
                      {"complex_components", result.panels.components},
                      {"alternatives", result.completion.alternatives.size()},
                      {"stage_ms", result.stage_ms},
                      {"total_ms", total_ms},
                      {"surface", surface_json(result.surface)}};
  j["alternative"] = options.alternative;
  j["options"] = {{"resolution", options.surface.resolution},
                  {"inflation", options.surface.inflation},
                  {"smoothing", options.surface.smoothing},
                  {"time_limit_seconds", options.time_limit_seconds}};
  if (!result.completion.alternatives.empty()) {
    const CompletionAlternative& a = result.completion.alternatives[std::min<std::size_t>(
        options.alternative, result.completion.alternatives.size() - 1)];
    j["completion"] = {
        {"energy", a.energy}, {"score", a.score}, {"genus", a.genus}, {"components", a.components}};
  }
  return j;
}

}  // namespace smoothsketch
