// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bounds.hpp"
#include "labeled_drawing_json.hpp"
#include "smoothsketch/completion_report.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch {

namespace {

const CompletionAlternative& pick(const Completion& c, int k) {
  if (k < 0 || k >= static_cast<int>(c.alternatives.size()))
    throw Error("there are only " + std::to_string(c.alternatives.size()) +
                " completions; PipelineOptions::alternative " + std::to_string(k) +
                " does not exist");
  return c.alternatives[k];
}

// A maximal stretch of one curve with constant visibility and label: [begin, end) segments.
struct Stretch {
  int begin, end;
};
std::vector<Stretch> stretches(const LabeledCurve& c) {
  const int n = static_cast<int>(c.points.size());
  std::vector<int> cuts;
  std::vector<bool> cusp(n, false);
  for (int k : c.cusps) cusp[k] = true;
  for (int i = 0; i < n; ++i) {
    const int p = (i + n - 1) % n;
    if (c.visible[i] != c.visible[p] || c.label[i] != c.label[p] || cusp[i]) cuts.push_back(i);
  }
  if (cuts.empty()) return {{0, n}};
  std::vector<Stretch> out;
  for (size_t k = 0; k < cuts.size(); ++k) {
    const int b = cuts[k], e = cuts[(k + 1) % cuts.size()];
    out.push_back({b, e > b ? e : e + n});
  }
  return out;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

const char* label_colour(int d) {
  static const char* colours[] = {"#000000", "#1f77b4", "#2ca02c", "#9467bd",
                                  "#d62728", "#8c564b", "#e377c2"};
  return colours[std::clamp(d, 0, 6)];
}

}  // namespace

std::string completion_svg(const PreparedSketch& sketch, const Completion& completion,
                           int alternative) {
  const CompletionAlternative& alt = pick(completion, alternative);
  auto scr = [&](Vec2 w) { return sketch.frame.to_screen(w); };
  core_detail::Bounds2 box;
  for (const auto& c : alt.labeled.curves)
    for (Vec2 w : c.points) box.add(scr(w));
  const double x0 = box.x0, y0 = box.y0, x1 = box.x1, y1 = box.y1;
  const double ext = std::max(x1 - x0, y1 - y0), m = 0.08 * ext, fs = ext / 38, sw = ext / 300;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << fmt(x0 - m) << " " << fmt(y0 - m)
    << " " << fmt(x1 - x0 + 2 * m) << " " << fmt(y1 - y0 + 2 * m) << "\" width=\"800\" height=\""
    << static_cast<int>(800 * (y1 - y0 + 2 * m) / (x1 - x0 + 2 * m)) << "\">\n";
  o << "<rect x=\"" << fmt(x0 - m) << "\" y=\"" << fmt(y0 - m) << "\" width=\""
    << fmt(x1 - x0 + 2 * m) << "\" height=\"" << fmt(y1 - y0 + 2 * m) << "\" fill=\"white\"/>\n";
  o << "<text x=\"" << fmt(x0 - m + fs * 0.5) << "\" y=\"" << fmt(y0 - m + fs * 1.2)
    << "\" font-size=\"" << fmt(fs) << "\" font-family=\"sans-serif\">alternative " << alternative
    << " of " << completion.alternatives.size() << ": energy " << fmt(alt.energy) << ", score "
    << fmt(alt.score) << ", genus " << alt.genus << ", components " << alt.components
    << "</text>\n";
  // Sheet counts per region (n = 2 w).
  for (const auto& f : alt.faces) {
    const Vec2 p = scr(f.sample);
    o << "<text x=\"" << fmt(p.x) << "\" y=\"" << fmt(p.y) << "\" font-size=\"" << fmt(fs * 0.9)
      << "\" fill=\"#999999\" text-anchor=\"middle\" font-family=\"sans-serif\">n=" << f.sheets
      << "</text>\n";
  }
  for (const auto& c : alt.labeled.curves) {
    const int n = static_cast<int>(c.points.size());
    for (const Stretch& st : stretches(c)) {
      const bool vis = c.visible[st.begin % n];
      const int d = c.label[st.begin % n];
      o << "<polyline fill=\"none\" stroke=\"" << label_colour(d) << "\" stroke-width=\""
        << fmt(vis ? 2 * sw : sw) << "\""
        << (vis ? "" : " stroke-dasharray=\"" + fmt(4 * sw) + " " + fmt(3 * sw) + "\"")
        << " points=\"";
      for (int i = st.begin; i <= st.end; ++i) {
        const Vec2 p = scr(c.points[i % n]);
        o << fmt(p.x) << "," << fmt(p.y) << " ";
      }
      o << "\"/>\n";
      // Label at the stretch's midpoint, pushed a little to the contour's right.
      const int mid = (st.begin + st.end) / 2;
      const Vec2 a = c.points[mid % n], b = c.points[(mid + 1) % n];
      const Vec2 p = scr(0.5 * (a + b)),
                 q = scr(0.5 * (a + b) - 0.03 * left_normal(normalized(b - a)));
      (void)p;
      o << "<text x=\"" << fmt(q.x) << "\" y=\"" << fmt(q.y + fs * 0.35) << "\" font-size=\""
        << fmt(fs) << "\" fill=\"" << label_colour(d)
        << "\" text-anchor=\"middle\" font-family=\"sans-serif\">" << d << "</text>\n";
    }
    for (int k : c.cusps) {
      const bool visible_cusp = c.visible[k] || c.visible[(k + n - 1) % n];
      const Vec2 p = scr(c.points[k]);
      o << "<circle cx=\"" << fmt(p.x) << "\" cy=\"" << fmt(p.y) << "\" r=\"" << fmt(3 * sw)
        << "\" fill=\"" << (visible_cusp ? "#d62728" : "#ff7f0e") << "\"/>\n";
      o << "<text x=\"" << fmt(p.x + fs * 0.4) << "\" y=\"" << fmt(p.y - fs * 0.4)
        << "\" font-size=\"" << fmt(fs) << "\" font-weight=\"bold\" fill=\""
        << (visible_cusp ? "#d62728" : "#ff7f0e") << "\" font-family=\"sans-serif\">"
        << (visible_cusp ? "C" : "H") << "</text>\n";
    }
  }
  for (const Endpoint& e : sketch.endpoints) {
    if (e.kind != EndpointKind::TJunction) continue;
    const Vec2 p = scr(e.position);
    o << "<rect x=\"" << fmt(p.x - 3 * sw) << "\" y=\"" << fmt(p.y - 3 * sw) << "\" width=\""
      << fmt(6 * sw) << "\" height=\"" << fmt(6 * sw) << "\" fill=\"#17becf\"/>\n";
    o << "<text x=\"" << fmt(p.x + fs * 0.4) << "\" y=\"" << fmt(p.y + fs * 1.1)
      << "\" font-size=\"" << fmt(fs)
      << "\" font-weight=\"bold\" fill=\"#17becf\" font-family=\"sans-serif\">T</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

std::string completion_json(const PreparedSketch& s, const Completion& completion, int alternative,
                            const std::string& name) {
  using nlohmann::json;
  const CompletionAlternative& alt = pick(completion, alternative);
  auto to_drawing = [&](Vec2 w) {
    const Vec2 p = s.frame.to_screen(w);
    return Vec2{p.x, -p.y};
  };
  auto out = [&](Vec2 w) {
    const Vec2 p = to_drawing(w);
    return json::array({p.x, p.y});
  };
  json j = core_detail::labeled_drawing_document(alt.labeled, name, to_drawing);
  j["frame"] = "drawing units, (x, -y_screen)";
  for (size_t c = 0; c < j["curves"].size(); ++c)
    j["curves"][c]["name"] = "curve" + std::to_string(c);
  j["alternative"] = alternative;
  j["expect"] = {{"chi", alt.euler_characteristic}, {"components", alt.components}};
  json eps = json::array();
  for (const auto& e : completion.endpoints)
    eps.push_back({{"endpoint", e.endpoint},
                   {"stroke", s.endpoints[e.endpoint].stroke},
                   {"role", e.is_end ? "E" : "S"},
                   {"kind", e.is_t ? "T" : "cusp"},
                   {"position", out(e.position)},
                   {"ray", {e.ray.x, e.ray.y}},
                   {"tangent", {e.tangent.x, e.tangent.y}},
                   {"hidden_label", e.hidden_label}});
  j["endpoints"] = eps;
  json pairs = json::array();
  for (const auto& p : completion.pairs)
    pairs.push_back({{"from", p.from_endpoint},
                     {"to", p.to_endpoint},
                     {"kind", path_kind_name(p.kind)},
                     {"energy", p.energy},
                     {"likelihood", std::exp(-p.energy)}});
  j["pairs"] = pairs;
  json alts = json::array();
  for (size_t k = 0; k < completion.alternatives.size(); ++k) {
    const auto& a = completion.alternatives[k];
    json paths = json::array();
    for (const auto& p : a.paths)
      paths.push_back({{"from", p.from_endpoint},
                       {"to", p.to_endpoint},
                       {"kind", path_kind_name(p.kind)},
                       {"energy", p.energy},
                       {"e_curve", p.e_curve},
                       {"e_endpoints", p.e_endpoints},
                       {"hidden_cusps", p.hidden_cusps.size()}});
    alts.push_back({{"rank", k},
                    {"energy", a.energy},
                    {"score", a.score},
                    {"genus", a.genus},
                    {"components", a.components},
                    {"euler_characteristic", a.euler_characteristic},
                    {"reversed_strokes", input_strokes(s, a.reversed_strokes)},
                    {"paths", paths}});
  }
  j["alternatives"] = alts;
  j["ranking"] =
      "score = sum of pair energies (E_curve + E_endpoints) + component_penalty per component "
      "beyond the first + extra_cusp_penalty per hidden cusp beyond the paper's minimum; lower is "
      "better";
  json faces = json::array();
  for (const auto& f : alt.faces)
    faces.push_back({{"sample", out(f.sample)}, {"sheets", f.sheets}});
  j["faces"] = faces;
  j["configurations_checked"] = completion.configurations_checked;
  return j.dump(1);
}

}  // namespace smoothsketch
