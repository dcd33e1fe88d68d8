// SPDX-License-Identifier: GPL-3.0-or-later
// SVG sketches: each drawable element or subpath becomes one stroke, in viewport pixels
// (the root viewBox mapped onto width x height as a browser renders it).
#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>

#include "input_checks.hpp"
#include "polyline.hpp"
#include "prepare_work.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/sketch.hpp"
#include "svg_geometry.hpp"

namespace smoothsketch {
namespace {

using svg::Affine;
constexpr std::size_t kMaxSvgPoints = 4'000'000;
constexpr int kMaxUseDepth = 16;
constexpr int kMaxNesting = 200;
constexpr std::size_t kMaxElementVisits =
    200'000;  // element depth; deeper files are refused, never recursed into
constexpr double kPi = 3.14159265358979323846;
// Curves are flattened to within this fraction of the outermost viewport's diagonal: finer than
// the pipeline's resampling of the drawing.
constexpr double kFlatteningTolerance = 1e-4;

// Elements that draw nothing and whose content is not drawn directly.
const std::set<std::string> kSkipped = {
    "defs",           "symbol",         "clipPath", "mask",   "marker",   "pattern",
    "linearGradient", "radialGradient", "stop",     "filter", "title",    "desc",
    "metadata",       "style",          "cursor",   "font",   "font-face"};
// Elements that would draw something this reader cannot turn into strokes.
const std::set<std::string> kUnsupported = {"text",
                                            "tspan",
                                            "textPath",
                                            "image",
                                            "foreignObject",
                                            "switch",
                                            "video",
                                            "audio",
                                            "iframe",
                                            "canvas",
                                            "script",
                                            "animate",
                                            "animateTransform",
                                            "animateMotion",
                                            "set",
                                            "mesh",
                                            "meshgradient"};

std::string local_name(const pugi::xml_node& n) {
  std::string name = n.name();
  if (name.rfind("svg:", 0) == 0) name.erase(0, 4);
  return name;
}

class SvgReader {
 public:
  SvgReader(const std::string& text, const Deadline& deadline) : text_(text), deadline_(deadline) {}

  Sketch read() {
    reject_entities();
    const pugi::xml_parse_result r = doc_.load_buffer(
        text_.data(), text_.size(), pugi::parse_default | pugi::parse_doctype | pugi::parse_pi);
    if (!r)
      throw Error("malformed SVG (XML) at " + line_col(static_cast<std::size_t>(r.offset)) + ": " +
                  r.description());
    deadline_.check("reading the SVG: XML parse");
    pugi::xml_node root = doc_.document_element();
    if (local_name(root) != "svg")
      throw Error("not an SVG file: the root element is <" + std::string(root.name()) +
                  ">, expected <svg>");
    check_references(doc_);
    index_ids(root);
    const Affine m = viewport(root, nullptr);
    walk_children(root, m, 0);
    if (sketch_.strokes.empty())
      throw Error(
          "the SVG has no strokes (no path, rect, circle, ellipse, line, polyline or polygon to "
          "draw)");
    deadline_.check("reading the SVG: shapes");
    orient_shapes();
    deadline_.check("reading the SVG: nesting of the shapes");
    for (int k = 0; k < static_cast<int>(sketch_.strokes.size()); ++k) {
      deadline_.poll("reading the SVG: checking coordinates", 64);
      const Stroke& s = sketch_.strokes[k];
      for (int i = 0; i < static_cast<int>(s.points.size()); ++i) {
        sketch_detail::check_coordinate(s.points[i].x, k, i);
        sketch_detail::check_coordinate(s.points[i].y, k, i);
      }
      sketch_detail::check_point_count(s, k);
    }
    return std::move(sketch_);
  }

 private:
  // --- security -------------------------------------------------------------------
  void reject_entities() const {
    const auto doctype = text_.find("<!DOCTYPE");
    if (text_.find("<!ENTITY") != std::string::npos ||
        (doctype != std::string::npos && text_.find('[', doctype) < text_.find('>', doctype)))
      throw Error(
          "the SVG declares XML entities (a DOCTYPE with an internal subset); this is not accepted",
          -1, -1,
          "remove the <!DOCTYPE ...[...]> block; entity expansion is refused to guard against "
          "'billion laughs' files");
  }

  static bool external(const std::string& ref) {
    std::size_t i = ref.find_first_not_of(" \t\r\n");
    return i != std::string::npos && ref[i] != '#';
  }

  // Any reference to another file or URL is refused: the sketch must be self-contained.
  void check_references(const pugi::xml_node& n, int depth = 0) {
    if (depth > kMaxNesting)
      throw Error(where(n) + "elements are nested more than 200 deep", -1, -1,
                  "flatten the groups");
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (c.type() == pugi::node_pi) {
        throw Error(where(c) + "processing instruction <?" + std::string(c.name()) +
                    "?> is not accepted (it may reference an external file)");
      }
      if (c.type() == pugi::node_doctype) continue;  // a plain DOCTYPE is never fetched
      if (c.type() != pugi::node_element) continue;
      const std::string name = local_name(c);
      for (pugi::xml_attribute a = c.first_attribute(); a; a = a.next_attribute()) {
        const std::string an = a.name();
        const std::string v = a.value();
        const bool href = an == "href" || an == "xlink:href" ||
                          (an.size() > 5 && an.substr(an.size() - 5) == ":href");
        if (href && name != "a" && external(v))
          throw Error(where(c) + "<" + name + "> references an external resource \"" + v + "\"", -1,
                      -1,
                      "the SVG must be self-contained; only references to '#id' in the same file "
                      "are allowed");
        for (std::size_t p = v.find("url("); p != std::string::npos; p = v.find("url(", p + 4)) {
          std::string inner = v.substr(p + 4);
          inner.erase(0, std::min(inner.find_first_not_of(" '\""), inner.size()));
          if (!inner.empty() && inner[0] != '#')
            throw Error(where(c) + "<" + name + "> references an external resource in " + an +
                            "=\"" + v + "\"",
                        -1, -1, "the SVG must be self-contained");
        }
      }
      if (name == "style") {
        const std::string css = c.child_value();
        if (css.find("@import") != std::string::npos ||
            (css.find("url(") != std::string::npos && css.find("url(#") == std::string::npos))
          throw Error(where(c) + "<style> references an external resource", -1, -1,
                      "the SVG must be self-contained");
      }
      check_references(c, depth + 1);
    }
  }

  // --- locations ----------------------------------------------------------------------
  std::string line_col(std::size_t offset) const {
    return sketch_detail::line_column(text_, offset);
  }
  std::string where(const pugi::xml_node& n) const {
    const auto off = n.offset_debug();
    std::string s = off >= 0 ? line_col(static_cast<std::size_t>(off)) : std::string("?");
    if (const char* id = n.attribute("id").value(); *id) s += " (id \"" + std::string(id) + "\")";
    return s + ": ";
  }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& what,
                         const std::string& hint = {}) const {
    throw Error(where(n) + "<" + local_name(n) + "> " + what,
                static_cast<int>(sketch_.strokes.size()), -1, hint);
  }

  // --- attributes ---------------------------------------------------------------------
  // A length in px; `percent_of` resolves percentages (NaN: not allowed / unknown).
  double length(const pugi::xml_node& n, const char* attr, double fallback,
                double percent_of = NAN) const {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a) return fallback;
    std::string v = a.value();
    v.erase(0, std::min(v.find_first_not_of(" \t\r\n"), v.size()));
    v.erase(v.find_last_not_of(" \t\r\n") + 1);
    if (v.empty() || v == "auto") return fallback;
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str()) fail(n, std::string("has a bad ") + attr + "=\"" + v + "\"");
    const std::string unit = end;
    static const std::map<std::string, double> units = {
        {"", 1},           {"px", 1},  {"pt", 4.0 / 3}, {"pc", 16}, {"mm", 96 / 25.4},
        {"cm", 96 / 2.54}, {"in", 96}, {"em", 16},      {"ex", 8}};
    if (unit == "%") {
      if (std::isnan(percent_of)) return fallback;
      return x / 100 * percent_of;
    }
    const auto u = units.find(unit);
    if (u == units.end()) fail(n, std::string("has an unknown unit in ") + attr + "=\"" + v + "\"");
    if (!std::isfinite(x)) fail(n, std::string("has a non-finite ") + attr);
    return x * u->second;
  }

  Affine transform_of(const pugi::xml_node& n) const {
    const pugi::xml_attribute t = n.attribute("transform");
    if (!t) return {};
    try {
      return svg::parse_transform(t.value());
    } catch (const std::runtime_error& e) {
      fail(n, std::string("has a bad transform: ") + e.what());
    }
  }

  bool hidden(const pugi::xml_node& n) const {
    if (std::strcmp(n.attribute("display").value(), "none") == 0) return true;
    std::string style = n.attribute("style").value();
    style.erase(std::remove_if(style.begin(), style.end(), [](char c) { return c == ' '; }),
                style.end());
    return style.find("display:none") != std::string::npos;
  }

  // --- viewports ----------------------------------------------------------------------
  // The transform an <svg> element establishes: x/y offset (nested only), then the
  // viewBox fitted into width x height by preserveAspectRatio.
  Affine viewport(const pugi::xml_node& n, const Vec2* parent_size) {
    std::vector<double> vb;
    if (const pugi::xml_attribute a = n.attribute("viewBox")) {
      try {
        vb = svg::parse_number_list(a.value());
      } catch (const std::runtime_error& e) {
        fail(n, std::string("has a bad viewBox: ") + e.what());
      }
      if (vb.size() != 4) fail(n, "has a viewBox without 4 numbers");
      if (!(vb[2] > 0 && vb[3] > 0)) fail(n, "has a viewBox with a non-positive width or height");
    }
    const double pw = parent_size ? parent_size->x : NAN, ph = parent_size ? parent_size->y : NAN;
    double w = length(n, "width", NAN, pw), h = length(n, "height", NAN, ph);
    if (!vb.empty()) {
      if (std::isnan(w) && std::isnan(h)) {
        w = vb[2];
        h = vb[3];
      } else if (std::isnan(w)) {
        w = h * vb[2] / vb[3];
      } else if (std::isnan(h)) {
        h = w * vb[3] / vb[2];
      }
    }
    if (std::isnan(w)) w = std::isnan(pw) ? 300 : pw;
    if (std::isnan(h)) h = std::isnan(ph) ? 150 : ph;
    if (!(w > 0 && h > 0)) fail(n, "has a non-positive width or height");
    size_ = {w, h};
    if (!parent_size) tolerance_ = kFlatteningTolerance * std::hypot(w, h);
    Affine m;
    if (parent_size) {
      m.e = length(n, "x", 0, pw);
      m.f = length(n, "y", 0, ph);
    }
    if (vb.empty()) return m;
    std::string par = n.attribute("preserveAspectRatio").value();
    double sx = w / vb[2], sy = h / vb[3];
    double ax = 0.5, ay = 0.5;  // xMidYMid
    if (par.find("none") != std::string::npos) {
      ax = ay = 0;
    } else {
      const double s = par.find("slice") != std::string::npos ? std::max(sx, sy) : std::min(sx, sy);
      sx = sy = s;
      if (par.find("xMin") != std::string::npos) ax = 0;
      if (par.find("xMax") != std::string::npos) ax = 1;
      if (par.find("YMin") != std::string::npos) ay = 0;
      if (par.find("YMax") != std::string::npos) ay = 1;
    }
    const Affine fit{
        sx, 0, 0, sy, -vb[0] * sx + ax * (w - vb[2] * sx), -vb[1] * sy + ay * (h - vb[3] * sy)};
    return m.then_after(fit);
  }

  // --- the element walk ------------------------------------------------------------------
  void index_ids(const pugi::xml_node& n, int depth = 0) {
    if (depth > kMaxNesting) return;  // refused by check_references
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element) continue;
      if (const char* id = c.attribute("id").value(); *id) ids_.emplace(id, c);
      index_ids(c, depth + 1);
    }
  }

  void walk_children(const pugi::xml_node& n, const Affine& m, int use_depth) {
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) element(c, m, use_depth);
  }

  void element(const pugi::xml_node& n, const Affine& parent, int use_depth) {
    deadline_.poll("reading the SVG: elements", 256);
    if (++visited_ > kMaxElementVisits)
      throw LimitError("the SVG expands to more than 200000 elements (through <use>)", -1, -1,
                       "reduce nested <use> references");
    const std::string name = local_name(n);
    if (name.find(':') != std::string::npos) return;  // another namespace (inkscape:, sodipodi:)
    if (kSkipped.count(name)) return;
    if (kUnsupported.count(name))
      fail(n, "is not supported", "convert text, images and other objects to paths");
    if (hidden(n)) return;
    const Affine m = parent.then_after(transform_of(n));
    if (name == "g" || name == "a") return walk_children(n, m, use_depth);
    if (name == "svg") {
      const Vec2 outer = size_;
      const Affine inner = m.then_after(viewport(n, &outer));
      walk_children(n, inner, use_depth);
      size_ = outer;
      return;
    }
    if (name == "use") return use(n, m, use_depth);
    if (name == "path") return path(n, m);
    if (name == "rect") return rect(n, m);
    if (name == "circle" || name == "ellipse") return ellipse(n, m, name == "circle");
    if (name == "line") return line(n, m);
    if (name == "polyline" || name == "polygon") return poly(n, m, name == "polygon");
    fail(n, "is not supported",
         "use path, rect, circle, ellipse, line, polyline, polygon, g, use or svg");
  }

  void use(const pugi::xml_node& n, const Affine& m, int depth) {
    std::string ref = n.attribute("href").value();
    if (ref.empty()) ref = n.attribute("xlink:href").value();
    if (ref.empty() || ref[0] != '#') fail(n, "has no '#id' reference");
    const auto it = ids_.find(ref.substr(1));
    if (it == ids_.end()) fail(n, "references \"" + ref + "\", which is not in the file");
    if (depth >= kMaxUseDepth) fail(n, "nests <use> references too deeply (a reference cycle?)");
    const Affine shifted = m.then_after(Affine{1, 0, 0, 1, length(n, "x", 0), length(n, "y", 0)});
    const pugi::xml_node target = it->second;
    const std::string tname = local_name(target);
    if (tname == "symbol") return walk_children(target, shifted, depth + 1);
    element(target, shifted, depth + 1);
  }

  void add(const pugi::xml_node& n, std::vector<Vec2> pts, bool closed, bool shape) {
    total_ += pts.size();
    if (total_ > kMaxSvgPoints)
      throw LimitError("the SVG flattens to more than 4000000 points",
                       static_cast<int>(sketch_.strokes.size()));
    if (closed && pts.size() > 2 && pts.back() == pts.front()) pts.pop_back();
    sketch_.strokes.push_back({std::move(pts), closed});
    is_shape_.push_back(shape);
  }

  void path(const pugi::xml_node& n, const Affine& m) {
    std::vector<svg::Subpath> subs;
    try {
      subs = svg::flatten_path(n.attribute("d").value(), m, tolerance_, kMaxSvgPoints - total_);
    } catch (const std::length_error&) {
      throw LimitError("the SVG flattens to more than 4000000 points",
                       static_cast<int>(sketch_.strokes.size()));
    } catch (const std::runtime_error& e) {
      fail(n, std::string("has bad path data: ") + e.what());
    }
    // A lone moveto draws nothing; but a path that draws nothing at all is reported (as a
    // stroke with too few points) rather than silently dropped.
    const bool draws = std::any_of(subs.begin(), subs.end(),
                                   [](const svg::Subpath& s) { return s.points.size() >= 2; });
    for (svg::Subpath& s : subs) {
      if (s.points.size() < 2 && draws) continue;
      add(n, std::move(s.points), s.closed, false);
      if (!draws) break;
    }
  }

  void rect(const pugi::xml_node& n, const Affine& m) {
    const double x = length(n, "x", 0, size_.x), y = length(n, "y", 0, size_.y);
    const double w = length(n, "width", 0, size_.x), h = length(n, "height", 0, size_.y);
    if (!(w > 0 && h > 0))
      fail(n, "has zero or negative width or height (it would be a zero-area stroke)");
    double rx = length(n, "rx", NAN, size_.x), ry = length(n, "ry", NAN, size_.y);
    if (std::isnan(rx)) rx = std::isnan(ry) ? 0 : ry;
    if (std::isnan(ry)) ry = rx;
    rx = std::clamp(rx, 0.0, w / 2);
    ry = std::clamp(ry, 0.0, h / 2);
    std::vector<Vec2> pts;
    if (rx == 0 || ry == 0) {
      for (Vec2 p : {Vec2{x, y}, Vec2{x + w, y}, Vec2{x + w, y + h}, Vec2{x, y + h}})
        pts.push_back(m.apply(p));
    } else {
      // Clockwise on screen like SVG: top edge, right, bottom, left, with quarter arcs.
      const Vec2 corners[4] = {
          {x + w - rx, y + ry}, {x + w - rx, y + h - ry}, {x + rx, y + h - ry}, {x + rx, y + ry}};
      for (int k = 0; k < 4; ++k)
        svg::flatten_ellipse_arc(pts, corners[k], rx, ry, 0, -kPi / 2 + k * kPi / 2, kPi / 2, m,
                                 tolerance_, true);
    }
    add(n, std::move(pts), true, true);
  }

  void ellipse(const pugi::xml_node& n, const Affine& m, bool circle) {
    const double cx = length(n, "cx", 0, size_.x), cy = length(n, "cy", 0, size_.y);
    double rx, ry;
    if (circle) {
      rx = ry = length(n, "r", 0, std::hypot(size_.x, size_.y) / std::sqrt(2.0));
    } else {
      rx = length(n, "rx", NAN, size_.x);
      ry = length(n, "ry", NAN, size_.y);
      if (std::isnan(rx)) rx = ry;
      if (std::isnan(ry)) ry = rx;
    }
    if (!(rx > 0 && ry > 0))
      fail(n, "has a zero or negative radius (it would be a zero-area stroke)");
    std::vector<Vec2> pts;
    svg::flatten_ellipse_arc(pts, {cx, cy}, rx, ry, 0, 0, 2 * kPi, m, tolerance_, true);
    pts.pop_back();  // the full turn repeats the first point
    add(n, std::move(pts), true, true);
  }

  void line(const pugi::xml_node& n, const Affine& m) {
    const Vec2 a{length(n, "x1", 0, size_.x), length(n, "y1", 0, size_.y)};
    const Vec2 b{length(n, "x2", 0, size_.x), length(n, "y2", 0, size_.y)};
    add(n, {m.apply(a), m.apply(b)}, false, false);
  }

  void poly(const pugi::xml_node& n, const Affine& m, bool closed) {
    std::vector<double> v;
    try {
      v = svg::parse_number_list(n.attribute("points").value());
    } catch (const std::runtime_error& e) {
      fail(n, std::string("has bad points: ") + e.what());
    }
    if (v.size() % 2) fail(n, "has an odd number of coordinates in its points");
    std::vector<Vec2> pts;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) pts.push_back(m.apply({v[i], v[i + 1]}));
    add(n, std::move(pts), closed, closed);
  }

  // Basic shapes have no drawing direction of their own: orient closed ones by nesting
  // parity (outermost counter-clockwise as seen). Paths keep their direction.
  void orient_shapes() {
    std::vector<sketch_detail::Polyline> polys;
    std::vector<bool> closed;
    for (const Stroke& s : sketch_.strokes) {
      polys.push_back(s.points);
      closed.push_back(s.closed && s.points.size() >= 3);
    }
    const std::vector<int> depth = sketch_detail::nesting_depths(polys, closed);
    for (std::size_t k = 0; k < polys.size(); ++k) {
      if (!is_shape_[k] || !closed[k]) continue;
      const bool ccw_seen = sketch_detail::signed_area(polys[k]) < 0;  // screen: y down
      if (ccw_seen != (depth[k] % 2 == 0))
        std::reverse(sketch_.strokes[k].points.begin(), sketch_.strokes[k].points.end());
    }
  }

  const std::string& text_;
  pugi::xml_document doc_;
  const Deadline& deadline_;
  std::map<std::string, pugi::xml_node> ids_;
  Sketch sketch_;
  std::vector<bool> is_shape_;
  std::size_t total_ = 0;
  std::size_t visited_ = 0;
  Vec2 size_{300, 150};
  double tolerance_ = 0.05;
};

}  // namespace

Sketch read_sketch_svg(const std::string& text) { return read_sketch_svg(text, Deadline()); }
Sketch read_sketch_svg(const std::string& text, const Deadline& deadline) {
  return SvgReader(text, deadline).read();
}

}  // namespace smoothsketch
