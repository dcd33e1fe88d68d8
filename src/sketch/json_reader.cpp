// The smoothsketch-strokes JSON format: reading with precise errors, and writing.
#include <nlohmann/json.hpp>
#include <string>

#include "sketch/input_checks.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {
namespace {

using nlohmann::json;
using sketch_detail::check_coordinate;

// nlohmann's message without its "[json.exception...] " prefix; it names line and column.
std::string plain(const std::exception& e) {
  std::string m = e.what();
  if (const auto k = m.find("] "); m.rfind("[json.exception", 0) == 0 && k != std::string::npos) m.erase(0, k + 2);
  return m;
}

// NaN / Infinity are not JSON; say so instead of a bare syntax error.
bool looks_like_nonfinite_literal(const std::string& text, std::size_t byte) {
  const std::size_t from = byte > 12 ? byte - 12 : 0;
  const std::string around = text.substr(from, 24);
  return around.find("NaN") != std::string::npos || around.find("nan") != std::string::npos ||
         around.find("Infinity") != std::string::npos || around.find("inf") != std::string::npos;
}

const char* type_name(const json& v) { return v.type_name(); }

double read_number(const json& v, int stroke, int point) {
  if (!v.is_number())
    throw Error(std::string("coordinate must be a number, got ") + type_name(v), stroke, point);
  const double d = v.get<double>();
  check_coordinate(d, stroke, point);
  return d;
}

Stroke read_stroke(const json& js, int k) {
  if (!js.is_object()) throw Error(std::string("stroke must be an object, got ") + type_name(js), k);
  Stroke s;
  if (auto c = js.find("closed"); c != js.end()) {
    if (!c->is_boolean()) throw Error(std::string("\"closed\" must be true or false, got ") + type_name(*c), k);
    s.closed = c->get<bool>();
  }
  auto pts = js.find("points");
  if (pts == js.end()) throw Error("stroke has no \"points\"", k, -1, "expected \"points\": [[x,y], ...]");
  if (!pts->is_array()) throw Error(std::string("\"points\" must be an array, got ") + type_name(*pts), k);
  s.points.reserve(pts->size());
  int i = 0;
  for (const json& p : *pts) {
    if (!p.is_array() || p.size() != 2)
      throw Error("point must be an array [x, y] of two numbers", k, i);
    s.points.push_back({read_number(p[0], k, i), read_number(p[1], k, i)});
    ++i;
  }
  sketch_detail::check_point_count(s, k);
  return s;
}

}  // namespace

Sketch read_sketch_json(const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
      throw Error("malformed JSON: the file is empty");
    if (looks_like_nonfinite_literal(text, e.byte))
      throw Error("malformed JSON: " + plain(e) + " (NaN and Infinity are not valid coordinates)", -1, -1,
                  "every coordinate must be a finite number");
    throw Error("malformed JSON: " + plain(e));
  } catch (const json::exception& e) {
    throw Error("malformed JSON: " + plain(e) + " (a number is too large)", -1, -1,
                "every coordinate must be a finite number");
  }
  if (!doc.is_object()) throw Error(std::string("the sketch must be a JSON object, got ") + type_name(doc));
  auto fmt = doc.find("format");
  if (fmt == doc.end())
    throw Error("missing \"format\"", -1, -1, "expected \"format\": \"smoothsketch-strokes\"");
  if (!fmt->is_string() || fmt->get<std::string>() != "smoothsketch-strokes")
    throw Error("unknown format " + fmt->dump(), -1, -1, "expected \"format\": \"smoothsketch-strokes\"");
  auto ver = doc.find("version");
  if (ver == doc.end()) throw Error("missing \"version\"", -1, -1, "expected \"version\": 1");
  if (!ver->is_number_integer() || ver->get<long long>() != 1)
    throw Error("unsupported version " + ver->dump(), -1, -1, "this program reads version 1");
  auto strokes = doc.find("strokes");
  if (strokes == doc.end()) throw Error("missing \"strokes\"", -1, -1, "expected \"strokes\": [ ... ]");
  if (!strokes->is_array()) throw Error(std::string("\"strokes\" must be an array, got ") + type_name(*strokes));
  if (strokes->empty()) throw Error("the sketch has no strokes");
  Sketch sketch;
  sketch.strokes.reserve(strokes->size());
  int k = 0;
  for (const json& js : *strokes) sketch.strokes.push_back(read_stroke(js, k++));
  return sketch;
}

std::string write_sketch_json(const Sketch& sketch) {
  json strokes = json::array();
  for (const Stroke& s : sketch.strokes) {
    json pts = json::array();
    for (Vec2 p : s.points) pts.push_back({p.x, p.y});
    strokes.push_back({{"points", std::move(pts)}, {"closed", s.closed}});
  }
  json doc = {{"format", "smoothsketch-strokes"}, {"version", 1}, {"strokes", std::move(strokes)}};
  return doc.dump() + "\n";
}

}  // namespace smoothsketch
