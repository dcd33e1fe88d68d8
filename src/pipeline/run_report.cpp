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

nlohmann::json run_report_json(const PipelineResult& r, const PipelineOptions& o) {
  const MeshTopology t = mesh_topology(r.mesh);
  int tjunctions = 0, cusps = 0;
  for (const Endpoint& e : r.prepared.endpoints)
    (e.kind == EndpointKind::TJunction ? tjunctions : cusps)++;
  double total_ms = 0;
  for (const auto& [stage, ms] : r.stage_ms) total_ms += ms;
  const StrokeChanges changes = stroke_changes(r.prepared);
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
                      {"strokes", r.prepared.strokes.size()},
                      {"endpoints", r.prepared.endpoints.size()},
                      {"reversed_strokes", changes.reversed},
                      {"joined_strokes", changes.joined},
                      {"tjunctions", tjunctions},
                      {"cusps", cusps},
                      {"panels", r.panels.panels.size()},
                      {"clusters", r.panels.clusters.size()},
                      {"complex_euler_characteristic", r.panels.euler_characteristic},
                      {"complex_genus", r.panels.genus},
                      {"complex_components", r.panels.components},
                      {"alternatives", r.completion.alternatives.size()},
                      {"stage_ms", r.stage_ms},
                      {"total_ms", total_ms},
                      {"surface", surface_json(r.surface)}};
  j["alternative"] = o.alternative;
  j["options"] = {{"resolution", o.surface.resolution},
                  {"inflation", o.surface.inflation},
                  {"smoothing", o.surface.smoothing},
                  {"time_limit_seconds", o.time_limit_seconds}};
  if (!r.completion.alternatives.empty()) {
    const CompletionAlternative& a = r.completion.alternatives[std::min<std::size_t>(
        o.alternative, r.completion.alternatives.size() - 1)];
    j["completion"] = {
        {"energy", a.energy}, {"score", a.score}, {"genus", a.genus}, {"components", a.components}};
  }
  return j;
}

}  // namespace smoothsketch
