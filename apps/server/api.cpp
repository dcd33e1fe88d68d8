// SPDX-License-Identifier: GPL-3.0-or-later
#include "server/api.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <new>

#include <nlohmann/json.hpp>

#include "server/report.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/mesh_io.hpp"
#include "smoothsketch/options.hpp"
#include "smoothsketch/pipeline.hpp"

namespace smoothsketch::server {

using nlohmann::json;

std::string json_text(const json& j) {
  // Messages can quote the client's bytes, which need not be UTF-8: replace, never throw.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

Reply error_reply(int status, const std::string& kind, const std::string& message, int stroke,
                  int point, const std::string& what, const std::string& hint) {
  // Library messages name options by their library names; say them as this API's parameters.
  auto said = [](const std::string& text) {
    return in_app_terms(text, [](const OptionSpec& o) { return o.web_api ? o.name : ""; });
  };
  json e = {{"kind", kind},
            {"message", said(message)},
            {"what", said(what.empty() ? message : what)},
            {"stroke", stroke >= 0 ? json(stroke) : json(nullptr)},
            {"point", point >= 0 ? json(point) : json(nullptr)},
            {"hint", said(hint)}};
  Reply r;
  r.status = status;
  r.body = json_text(json{{"error", e}});
  return r;
}

namespace {
// A bad query parameter: answered as invalid input, naming the parameter.
struct BadParam {
  std::string message;
};

std::string param(const Params& p, const std::string& key, const std::string& fallback) {
  auto it = p.find(key);
  return it == p.end() ? fallback : it->second;
}

double number_param(const Params& p, const std::string& key, double fallback, double lo,
                    double hi) {
  auto it = p.find(key);
  if (it == p.end() || it->second.empty()) return fallback;
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != it->second.size() || !std::isfinite(v) || v < lo || v > hi)
    throw BadParam{"parameter '" + key + "' must be a number in [" + json(lo).dump() + ", " +
                   json(hi).dump() + "], got '" + it->second + "'"};
  return v;
}

std::string choices_text(const OptionSpec& spec) {
  std::string text;
  for (std::size_t i = 0; i < spec.choices.size(); ++i)
    text += (i == 0 ? "" : i + 1 == spec.choices.size() ? " or " : ", ") + spec.choices[i];
  return text;
}

bool is_svg(const std::string& content_type, const std::string& body) {
  if (content_type.find("svg") != std::string::npos) return true;
  const size_t first = body.find_first_not_of(" \t\r\n");
  return first != std::string::npos && body[first] == '<';
}

Sketch parse_sketch(const std::string& body, const std::string& content_type,
                    const Deadline& deadline = {}) {
  if (body.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Error("the request body is empty", -1, -1, "send a smoothsketch-strokes JSON document");
  return is_svg(content_type, body) ? read_sketch_svg(body, deadline)
                                    : read_sketch_json(body, deadline);
}

// The table's web options from the query; the server's limits cap the resolution and time.
PipelineOptions options_from(const Params& p, const ApiLimits& limits) {
  PipelineOptions o;
  o.surface.resolution = std::min(o.surface.resolution, limits.max_resolution);
  o.time_limit_seconds = limits.time_limit_seconds;
  for (const OptionSpec& spec : pipeline_option_specs()) {
    if (!spec.web_api) continue;
    if (spec.is_choice()) {
      const std::string value = param(p, spec.name, spec.choice(o));
      if (!spec.set_choice(o, value))
        throw BadParam{"parameter '" + spec.name + "' must be " + choices_text(spec) + ", got '" +
                       value + "'"};
      continue;
    }
    double hi = spec.max;
    if (spec.name == "resolution") hi = std::min(hi, limits.max_resolution);
    if (spec.name == "time_limit") hi = std::min(hi, limits.time_limit_seconds);
    const double v = number_param(p, spec.name, spec.number(o), spec.min, hi);
    spec.set_number(o, spec.integer ? std::floor(v) : v);
  }
  return o;
}

// Maps every failure to one JSON reply; the page shows `message` and highlights `stroke`.
template <class F>
Reply guarded(F&& body) {
  try {
    return body();
  } catch (const BadParam& e) {
    return error_reply(400, "bad_parameter", e.message);
  } catch (const NotCompletableError& e) {
    return error_reply(422, "not_completable", e.what(), e.stroke(), e.point(), e.message(),
                       e.hint());
  } catch (const LimitError& e) {
    return error_reply(422, "limit", e.what(), e.stroke(), e.point(), e.message(), e.hint());
  } catch (const IoError& e) {
    // The drawing was fine but the result cannot be encoded as asked (float range).
    return error_reply(422, "output", e.what(), e.stroke(), e.point(), e.message(), e.hint());
  } catch (const Error& e) {
    return error_reply(400, "invalid_input", e.what(), e.stroke(), e.point(), e.message(),
                       e.hint());
  } catch (const std::bad_alloc&) {
    return error_reply(422, "limit", "out of memory (the drawing is too large)");
  } catch (const std::exception& e) {
    return error_reply(500, "internal", std::string("internal error: ") + e.what());
  }
}

std::string float_json_array_vertices(const TriMesh& m) {
  // Single precision is plenty for display and keeps the reply small.
  json v = json::array();
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k)
      v.push_back(
          checked_float(m.vertices[i][k], i, k, "JSON mesh reply",
                        "ask for format=obj (full double precision) or scale the drawing down"));
  return v.dump();
}
}  // namespace

Reply api_mesh(const std::string& body, const std::string& content_type, const Params& params,
               const ApiLimits& limits, std::function<bool()> cancelled) {
  return guarded([&] {
    const std::string format = param(params, "format", "json");
    if (format != "json" && format != "glb" && format != "obj" && format != "ply" &&
        format != "stl")
      throw BadParam{"parameter 'format' must be json, glb, obj, ply or stl"};
    const std::string fit = param(params, "fit", "with");
    if (fit != "with" && fit != "after" && fit != "none")
      throw BadParam{"parameter 'fit' must be with, after or none"};
    PipelineOptions opt = options_from(params, limits);
    opt.cancelled = std::move(cancelled);
    const Sketch sketch = parse_sketch(body, content_type, pipeline_deadline(opt));
    auto result = std::make_shared<const PipelineResult>(run_pipeline(sketch, opt));
    json report = report_json(*result, opt);
    // Exports always carry the fit; the page's JSON can have it later or never.
    if (format == "json" && fit != "with") report.erase("fit");
    Reply r;
    if (format != "json") {
      r.body = encode_mesh(result->mesh, format);
      r.content_type = format == "glb"   ? "model/gltf-binary"
                       : format == "obj" ? "text/plain; charset=utf-8"
                                         : "application/octet-stream";
      r.headers["X-Smoothsketch-Report"] = json_text(report);
      r.headers["Content-Disposition"] = "attachment; filename=\"smoothsketch." + format + "\"";
      return r;
    }
    const CompletionAlternative* alt = result->completion.alternatives.empty()
                                           ? nullptr
                                           : &result->completion.alternatives[opt.alternative];
    json faces = json::array();
    for (const Tri& f : result->mesh.faces)
      for (int i : f) faces.push_back(i);
    // Splice the big vertex array in as text so it is serialized once, in single precision.
    json rest = {{"report", report},
                 {"overlay", overlay_json(result->prepared, result->labeled, alt)}};
    r.body = "{\"format\":\"smoothsketch-mesh-reply\",\"version\":1,\"mesh\":{\"vertices\":" +
             float_json_array_vertices(result->mesh) + ",\"faces\":" + faces.dump() + "}," +
             json_text(rest).substr(1);
    if (fit == "after") {
      r.content_type = "application/x-ndjson; charset=utf-8";
      r.then = [result] {
        return json_text(json{{"fit", fit_json(result->prepared, result->mesh)}});
      };
    }
    return r;
  });
}

Reply api_complete(const std::string& body, const std::string& content_type, const Params& params,
                   const ApiLimits& limits, std::function<bool()> cancelled) {
  return guarded([&] {
    PipelineOptions opt = options_from(params, limits);
    opt.cancelled = std::move(cancelled);
    const Deadline deadline = pipeline_deadline(opt);
    opt.prepare.deadline = deadline;  // the stages poll it from inside
    opt.completion.deadline = deadline;
    const Sketch sketch = parse_sketch(body, content_type, deadline);
    check_sketch_limits(sketch, opt.limits);
    const auto t0 = std::chrono::steady_clock::now();
    PreparedSketch prepared = prepare_sketch(sketch, opt.prepare);
    deadline.check("completing the drawing");
    check_endpoint_limit(prepared, opt.limits);
    const auto t1 = std::chrono::steady_clock::now();
    json j = {{"format", "smoothsketch-complete-reply"}, {"version", 1}};
    if (!prepared.has_endpoints() && prepared.reversible.empty()) {
      // Closed strokes only, none inside another: already complete, nothing hidden.
      std::vector<std::vector<Vec2>> closed;
      for (const Stroke& s : prepared.strokes) closed.push_back(s.points);
      j["overlay"] = overlay_json(prepared, closed_strokes_as_labeled_drawing(closed), nullptr);
      j["alternatives"] = json::array();
    } else {
      const Completion c = complete_choosing_directions(prepared, opt.completion, opt.alternative);
      if (c.alternatives.empty())
        throw NotCompletableError("no consistent completion of the drawing exists");
      const int k = std::min<int>(opt.alternative, static_cast<int>(c.alternatives.size()) - 1);
      j["overlay"] = overlay_json(prepared, c.alternatives[k].labeled, &c.alternatives[k]);
      j["alternatives"] = alternatives_json(prepared, c);
      j["alternative"] = k;
    }
    // Input strokes run against their drawn direction (the page turns their arrows round).
    j["reversed_strokes"] = stroke_changes(prepared).reversed;
    const auto t2 = std::chrono::steady_clock::now();
    j["stage_ms"] = {{"prepare", std::chrono::duration<double, std::milli>(t1 - t0).count()},
                     {"complete", std::chrono::duration<double, std::milli>(t2 - t1).count()}};
    deadline.check("completing the drawing");
    Reply r;
    r.body = json_text(j);
    return r;
  });
}

Reply api_sketch(const std::string& body, const std::string& content_type) {
  return guarded([&] {
    Reply r;
    r.body = write_sketch_json(parse_sketch(body, content_type));
    return r;
  });
}

}  // namespace smoothsketch::server
