// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothsketch/labeled_drawing.hpp"

#include <nlohmann/json.hpp>

#include "labeled_drawing_json.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch {

using nlohmann::json;

LabeledDrawing read_labeled_drawing_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(std::string("completed drawing is not valid JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != "smoothsketch-completed")
    throw Error(
        "not a smoothsketch-completed file (\"format\" must be \"smoothsketch-completed\")");
  LabeledDrawing d;
  try {
    for (const auto& c : j.at("curves")) {
      LabeledCurve curve;
      for (const auto& p : c.at("points"))
        curve.points.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
      for (const auto& v : c.at("visible")) curve.visible.push_back(v.get<bool>());
      curve.label = c.at("label").get<std::vector<int>>();
      curve.cusps = c.value("cusps", std::vector<int>{});
      curve.crossings = c.value("crossings", std::vector<int>{});
      const int curve_index = static_cast<int>(d.curves.size());
      if (curve.visible.size() != curve.points.size() || curve.label.size() != curve.points.size())
        throw Error("completed curve needs one visible flag and one label per segment",
                    curve_index);
      d.curves.push_back(std::move(curve));
    }
  } catch (const json::exception& e) {
    throw Error(std::string("malformed completed drawing: ") + e.what());
  }
  return d;
}

bool is_labeled_drawing_json(const std::string& text) {
  const std::string key = "\"format\"";
  std::size_t i = text.find(key);
  if (i == std::string::npos) return false;
  i = text.find_first_not_of(" \t\r\n", i + key.size());
  if (i == std::string::npos || text[i] != ':') return false;
  i = text.find_first_not_of(" \t\r\n", i + 1);
  return i != std::string::npos && text.compare(i, 24, "\"smoothsketch-completed\"") == 0;
}

namespace core_detail {
json labeled_drawing_document(const LabeledDrawing& drawing, const std::string& name,
                              const std::function<Vec2(Vec2)>& to_file) {
  json curves = json::array();
  for (const LabeledCurve& c : drawing.curves) {
    json pts = json::array();
    for (Vec2 p : c.points) {
      const Vec2 q = to_file(p);
      pts.push_back({q.x, q.y});
    }
    curves.push_back({{"points", pts},
                      {"visible", c.visible},
                      {"label", c.label},
                      {"cusps", c.cusps},
                      {"crossings", c.crossings}});
  }
  json j = {{"format", "smoothsketch-completed"},
            {"version", 1},
            {"coords", "world-y-up"},
            {"curves", curves}};
  if (!name.empty()) j["name"] = name;
  return j;
}
}  // namespace core_detail

std::string write_labeled_drawing_json(const LabeledDrawing& drawing, const std::string& name) {
  return core_detail::labeled_drawing_document(drawing, name, [](Vec2 p) { return p; }).dump();
}

LabeledDrawing closed_strokes_as_labeled_drawing(const std::vector<std::vector<Vec2>>& strokes) {
  LabeledDrawing d;
  for (const auto& s : strokes) {
    LabeledCurve c;
    c.points = s;
    c.visible.assign(s.size(), true);
    c.label.assign(s.size(), 0);
    d.curves.push_back(std::move(c));
  }
  return d;
}

}  // namespace smoothsketch
