#include "server/report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "smoothsketch/mesh_topology.hpp"

namespace smoothsketch::server {

using nlohmann::json;

namespace {
json point_json(const Frame& f, Vec2 world) {
  const Vec2 s = f.to_screen(world);
  return json::array({std::round(s.x * 1000) / 1000, std::round(s.y * 1000) / 1000});
}

bool near(Vec2 a, Vec2 b, double tol) { return norm(a - b) <= tol; }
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
        if (i >= 0 && i < static_cast<int>(p.points.size())) hidden_cusp_points.push_back(p.points[i]);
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
      if (hidden && !alternative) hidden_cusp_points.push_back(c.points[i]);
      else if (!hidden) visible_cusps.push_back(point_json(f, c.points[i]));
    }
    std::vector<int> labels(c.label.begin(), c.label.end());
    json visible = json::array();
    for (bool v : c.visible) visible.push_back(v);
    curves.push_back({{"points", pts}, {"visible", visible}, {"label", labels}, {"cusps", c.cusps}});
  }
  // Dedupe (a cusp can be listed by the path and by the curve).
  std::vector<Vec2> unique;
  for (Vec2 p : hidden_cusp_points)
    if (std::none_of(unique.begin(), unique.end(), [&](Vec2 q) { return near(p, q, 1e-9); })) unique.push_back(p);
  for (Vec2 p : unique) hidden_cusps.push_back(point_json(f, p));
  json endpoints = json::array();
  for (const Endpoint& e : prepared.endpoints)
    endpoints.push_back({{"stroke", e.stroke}, {"start", e.is_start},
                         {"kind", e.kind == EndpointKind::TJunction ? "T" : "cusp"},
                         {"position", point_json(f, e.position)}, {"occluder", e.occluder}});
  int hidden_segments = 0;
  for (const LabeledCurve& c : labeled.curves)
    hidden_segments += static_cast<int>(std::count(c.visible.begin(), c.visible.end(), false));
  return {{"frame", "drawing"}, {"curves", curves}, {"hidden_cusps", hidden_cusps},
          {"visible_cusps", visible_cusps}, {"endpoints", endpoints}, {"hidden_segments", hidden_segments}};
}

json alternatives_json(const PreparedSketch& prepared, const Completion& completion) {
  json out = json::array();
  for (const CompletionAlternative& a : completion.alternatives) {
    json paths = json::array();
    for (const HiddenPath& p : a.paths) {
      json pts = json::array();
      for (Vec2 q : p.points) pts.push_back(point_json(prepared.frame, q));
      paths.push_back({{"from_endpoint", p.from_endpoint}, {"to_endpoint", p.to_endpoint},
                       {"points", pts}, {"hidden_cusps", p.hidden_cusps}, {"energy", p.energy}});
    }
    out.push_back({{"energy", a.energy}, {"score", a.score}, {"genus", a.genus},
                   {"components", a.components}, {"paths", paths},
                   {"overlay", overlay_json(prepared, a.labeled, &a)}});
  }
  return out;
}

json fit_json(const Sketch& sketch, const TriMesh& m) {
  // Drawing points (screen frame) and their bounding box.
  std::vector<Vec2> drawn;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Stroke& s : sketch.strokes)
    for (Vec2 p : s.points) {
      drawn.push_back(p);
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
  const double diag = std::hypot(x1 - x0, y1 - y0);
  if (drawn.empty() || m.faces.empty() || !(diag > 0)) return nullptr;
  // Silhouette seen from +z: edges between a front-facing and a back-facing triangle.
  std::vector<double> nz(m.faces.size());
  for (size_t i = 0; i < m.faces.size(); ++i) {
    const Vec3 &a = m.vertices[m.faces[i][0]], &b = m.vertices[m.faces[i][1]], &c = m.vertices[m.faces[i][2]];
    nz[i] = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  }
  std::map<std::pair<int, int>, int> first_face;
  std::vector<Vec2> silhouette;
  for (size_t i = 0; i < m.faces.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      int u = m.faces[i][k], v = m.faces[i][(k + 1) % 3];
      auto key = std::minmax(u, v);
      auto [it, inserted] = first_face.emplace(key, static_cast<int>(i));
      if (inserted) continue;
      if ((nz[it->second] > 0) != (nz[i] > 0))
        for (int w : {u, v}) silhouette.push_back({m.vertices[w][0], -m.vertices[w][1]});
    }
  if (silhouette.empty()) return nullptr;
  // Brute force over bounded samples: a figure for people, not a metric for tests.
  auto sample = [](const std::vector<Vec2>& v, size_t cap) {
    if (v.size() <= cap) return v;
    std::vector<Vec2> out;
    for (size_t i = 0; i < cap; ++i) out.push_back(v[i * v.size() / cap]);
    return out;
  };
  const std::vector<Vec2> d = sample(drawn, 1500), s = sample(silhouette, 4000);
  double sum = 0, worst = 0;
  for (Vec2 p : d) {
    double best = std::numeric_limits<double>::infinity();
    for (Vec2 q : s) best = std::min(best, (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y));
    best = std::sqrt(best);
    sum += best, worst = std::max(worst, best);
  }
  double z0 = 1e300, z1 = -1e300;
  for (const Vec3& v : m.vertices) z0 = std::min(z0, v[2]), z1 = std::max(z1, v[2]);
  return {{"contour_to_silhouette_mean", sum / d.size() / diag},
          {"contour_to_silhouette_max", worst / diag},
          {"depth_to_diagonal", (z1 - z0) / diag},
          {"drawing_diagonal", diag},
          {"about", "distances from drawn points to the mesh silhouette seen from +z, as fractions of the drawing diagonal"}};
}

json report_json(const Sketch& sketch, const PipelineResult& r, const PipelineOptions& o) {
  const MeshTopology t = mesh_topology(r.mesh);
  int tjunctions = 0, cusps = 0;
  for (const Endpoint& e : r.prepared.endpoints) (e.kind == EndpointKind::TJunction ? tjunctions : cusps)++;
  double total = 0;
  for (const auto& [k, v] : r.stage_ms) total += v;
  json j = {{"vertices", t.vertices}, {"faces", t.faces}, {"edges", t.edges},
            {"components", t.components}, {"euler_characteristic", t.euler_characteristic},
            {"genus", t.genus}, {"closed", t.closed()}, {"edge_manifold", t.edge_manifold()},
            {"oriented", t.oriented()}, {"signed_volume", t.signed_volume},
            {"strokes", r.prepared.strokes.size()}, {"endpoints", r.prepared.endpoints.size()},
            {"tjunctions", tjunctions}, {"cusps", cusps},
            {"panels", r.panels.panels.size()}, {"clusters", r.panels.clusters.size()},
            {"complex_genus", r.panels.genus}, {"complex_components", r.panels.components},
            {"alternatives", r.completion.alternatives.size()}, {"alternative", o.alternative},
            {"stage_ms", r.stage_ms}, {"total_ms", total},
            {"options", {{"resolution", o.surface.resolution}, {"inflation", o.surface.inflation},
                         {"smoothing", o.surface.smoothing}, {"time_limit_seconds", o.time_limit_seconds}}}};
  if (!r.completion.alternatives.empty()) {
    const CompletionAlternative& a = r.completion.alternatives[std::min<size_t>(o.alternative, r.completion.alternatives.size() - 1)];
    j["completion"] = {{"energy", a.energy}, {"score", a.score}, {"genus", a.genus}, {"components", a.components}};
  }
  j["fit"] = fit_json(sketch, r.mesh);
  return j;
}

}  // namespace smoothsketch::server
