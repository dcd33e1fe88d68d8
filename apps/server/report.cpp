// SPDX-License-Identifier: GPL-3.0-or-later
#include "server/report.hpp"

#include <algorithm>
#include <cmath>

#include "smoothsketch/eval.hpp"
#include "smoothsketch/run_report.hpp"

namespace smoothsketch::server {

using nlohmann::json;

namespace {
json point_json(const Frame& f, Vec2 world) {
  const Vec2 s = f.to_screen(world);
  return json::array({std::round(s.x * 1000) / 1000, std::round(s.y * 1000) / 1000});
}

// Points this near (world units) are one cusp listed twice.
constexpr double kSamePoint = 1e-9;

bool same_point(Vec2 a, Vec2 b) { return norm(a - b) <= kSamePoint; }

json stroke_points_json(const Frame& f, const std::vector<Vec2>& points) {
  json pts = json::array();
  for (Vec2 p : points) pts.push_back(point_json(f, p));
  return pts;
}
}  // namespace

json overlay_json(const PreparedSketch& prepared, const LabeledDrawing& labeled,
                  const CompletionAlternative* alternative) {
  const Frame& f = prepared.frame;
  json curves = json::array();
  json hidden_cusps = json::array();
  std::vector<Vec2> hidden_cusp_points;
  if (alternative)
    for (const HiddenPath& p : alternative->paths)
      for (int i : p.hidden_cusps)
        if (i >= 0 && i < static_cast<int>(p.points.size()))
          hidden_cusp_points.push_back(p.points[i]);
  json visible_cusps = json::array();
  for (const LabeledCurve& c : labeled.curves) {
    json pts = json::array();
    for (Vec2 p : c.points) pts.push_back(point_json(f, p));
    const int n = static_cast<int>(c.points.size());
    for (int i : c.cusps) {
      if (i < 0 || i >= n) continue;
      // A cusp between two hidden segments is a hidden cusp (paper section 4); keep the
      // completion's own list when it has one.
      const bool hidden = !c.visible[i] && !c.visible[(i + n - 1) % n];
      if (hidden && !alternative)
        hidden_cusp_points.push_back(c.points[i]);
      else if (!hidden)
        visible_cusps.push_back(point_json(f, c.points[i]));
    }
    std::vector<int> labels(c.label.begin(), c.label.end());
    json visible = json::array();
    for (bool v : c.visible) visible.push_back(v);
    curves.push_back(
        {{"points", pts}, {"visible", visible}, {"label", labels}, {"cusps", c.cusps}});
  }
  // Dedupe (a cusp can be listed by the path and by the curve).
  std::vector<Vec2> unique;
  for (Vec2 p : hidden_cusp_points)
    if (std::none_of(unique.begin(), unique.end(), [&](Vec2 q) { return same_point(p, q); }))
      unique.push_back(p);
  for (Vec2 p : unique) hidden_cusps.push_back(point_json(f, p));
  json endpoints = json::array();
  for (const Endpoint& e : prepared.endpoints)
    endpoints.push_back({{"stroke", e.stroke},
                         {"start", e.is_start},
                         {"kind", e.kind == EndpointKind::TJunction ? "T" : "cusp"},
                         {"position", point_json(f, e.position)},
                         {"occluder", e.occluder}});
  int hidden_segments = 0;
  for (const LabeledCurve& c : labeled.curves)
    hidden_segments += static_cast<int>(std::count(c.visible.begin(), c.visible.end(), false));
  // The strokes as the pipeline used them (joined, re-oriented): the page draws their arrows.
  json used = json::array();
  for (std::size_t i = 0; i < prepared.strokes.size(); ++i)
    used.push_back({{"source", i < prepared.source_stroke.size() ? prepared.source_stroke[i] : -1},
                    {"closed", prepared.strokes[i].closed},
                    {"points", stroke_points_json(f, prepared.strokes[i].points)}});
  return {{"frame", "drawing"},
          {"curves", curves},
          {"strokes", used},
          {"hidden_cusps", hidden_cusps},
          {"visible_cusps", visible_cusps},
          {"endpoints", endpoints},
          {"hidden_segments", hidden_segments}};
}

json alternatives_json(const PreparedSketch& prepared, const Completion& completion) {
  json out = json::array();
  for (const CompletionAlternative& a : completion.alternatives) {
    json paths = json::array();
    for (const HiddenPath& p : a.paths) {
      json pts = json::array();
      for (Vec2 q : p.points) pts.push_back(point_json(prepared.frame, q));
      paths.push_back({{"from_endpoint", p.from_endpoint},
                       {"to_endpoint", p.to_endpoint},
                       {"points", pts},
                       {"hidden_cusps", p.hidden_cusps},
                       {"energy", p.energy}});
    }
    out.push_back({{"energy", a.energy},
                   {"score", a.score},
                   {"genus", a.genus},
                   {"components", a.components},
                   {"reversed_strokes", input_strokes(prepared, a.reversed_strokes)},
                   {"paths", paths},
                   {"overlay", overlay_json(prepared, a.labeled, &a)}});
  }
  return out;
}

json fit_json(const PreparedSketch& prepared, const TriMesh& mesh) {
  // The library's fit report, at a raster size and with a self-intersection test cheap enough
  // for an interactive reply.
  EvalOptions eo;
  eo.raster = 384;
  eo.self_intersections = mesh.faces.size() <= 60000;
  return run_fit_json(prepared, mesh, eo);
}

json report_json(const PipelineResult& result, const PipelineOptions& options, bool with_fit) {
  json j = run_report_json(result, options);
  if (with_fit) j["fit"] = fit_json(result.prepared, result.mesh);
  return j;
}

}  // namespace smoothsketch::server
