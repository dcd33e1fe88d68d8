// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothsketch/options.hpp"

#include <stdexcept>

namespace smoothsketch {

namespace {
using O = PipelineOptions;

OptionSpec number(std::string name, std::string field, double min, double max, bool integer,
                  bool web_api, std::string help, std::function<double(const O&)> get,
                  std::function<void(O&, double)> set) {
  OptionSpec s;
  s.name = std::move(name);
  s.field = std::move(field);
  s.help = std::move(help);
  s.web_api = web_api;
  s.min = min;
  s.max = max;
  s.integer = integer;
  s.number = std::move(get);
  s.set_number = std::move(set);
  return s;
}

OptionSpec choice(std::string name, std::string field, std::vector<std::string> choices,
                  bool web_api, std::string help, std::function<std::string(const O&)> get,
                  std::function<bool(O&, const std::string&)> set) {
  OptionSpec s;
  s.name = std::move(name);
  s.field = std::move(field);
  s.help = std::move(help);
  s.web_api = web_api;
  s.choices = std::move(choices);
  s.choice = std::move(get);
  s.set_choice = std::move(set);
  return s;
}

// A choice between two names: `first` where is_first(o).
OptionSpec two_way(std::string name, std::string field, std::string first, std::string second,
                   std::string help, std::function<bool(const O&)> is_first,
                   std::function<void(O&, bool)> set_first) {
  return choice(
      std::move(name), std::move(field), {first, second}, false, std::move(help),
      [=](const O& o) { return is_first(o) ? first : second; },
      [=](O& o, const std::string& v) {
        if (v != first && v != second) return false;
        set_first(o, v == first);
        return true;
      });
}

// A size limit: any whole number. `also` is the same limit where preparation
// checks it (one limit, checked where it applies).
OptionSpec limit(std::string name, std::string field, std::string help,
                 std::size_t PipelineLimits::*member, std::size_t PrepareOptions::*also = nullptr) {
  return number(
      std::move(name), std::move(field), 0, 1e15, true, false, std::move(help),
      [member](const O& o) { return double(o.limits.*member); },
      [member, also](O& o, double v) {
        o.limits.*member = static_cast<std::size_t>(v);
        if (also) o.prepare.*also = o.limits.*member;
      });
}

std::vector<OptionSpec> make_specs() {
  std::vector<OptionSpec> s;
  s.push_back(number(
      "resolution", "SurfaceOptions::resolution", 0.1, 8, false, true,
      "Mesh resolution, 1 = default, larger is finer",
      [](const O& o) { return o.surface.resolution; },
      [](O& o, double v) { o.surface.resolution = v; }));
  s.push_back(number(
      "inflation", "SurfaceOptions::inflation", 0, 4, false, true, "Inflation, 1 = round",
      [](const O& o) { return o.surface.inflation; },
      [](O& o, double v) { o.surface.inflation = v; }));
  s.push_back(number(
      "smoothing", "SurfaceOptions::smoothing", 0, 4, false, true, "Smoothing strength, 0 = none",
      [](const O& o) { return o.surface.smoothing; },
      [](O& o, double v) { o.surface.smoothing = v; }));
  s.push_back(number(
      // As many as the completion lists (CompletionOptions::max_alternatives).
      "alternative", "PipelineOptions::alternative", 0, CompletionOptions{}.max_alternatives - 1,
      true, true, "Use the K-th ranked completion (0 = best)",
      [](const O& o) { return double(o.alternative); },
      [](O& o, double v) { o.alternative = static_cast<int>(v); }));
  s.push_back(number(
      "time_limit", "PipelineOptions::time_limit_seconds", 0.1, 3600, false, true,
      "Seconds before giving up on one drawing", [](const O& o) { return o.time_limit_seconds; },
      [](O& o, double v) { o.time_limit_seconds = v; }));
  s.push_back(choice(
      "orient", "PrepareOptions::orient", {"infer", "auto", "keep", "as-drawn"}, true, kOrientHelp,
      [](const O& o) {
        return o.prepare.orient == PrepareOptions::Orient::Infer ? "infer" : "keep";
      },
      [](O& o, const std::string& v) { return orient_from_name(v, &o.prepare.orient); }));
  s.push_back(two_way(
      "stage", "PipelineOptions::stop_after", "embedding", "final",
      "Stop after this stage: embedding | final",
      [](const O& o) { return o.stop_after == Stage::Embedding; },
      [](O& o, bool embedding) { o.stop_after = embedding ? Stage::Embedding : Stage::Final; }));
  s.push_back(number(
      "spring_steps", "SurfaceOptions::spring_steps", 0, 1000, true, false,
      "Mass-spring inflation steps after Taubin smoothing (paper section 6; 0 = off)",
      [](const O& o) { return double(o.surface.spring_steps); },
      [](O& o, double v) { o.surface.spring_steps = static_cast<int>(v); }));
  s.push_back(two_way(
      "remesher", "SurfaceOptions::remesher", "adaptive", "cgal",
      "adaptive (our graded remesher onto the analytic lift) | cgal (CGAL's isotropic remeshing)",
      [](const O& o) { return o.surface.remesher == Remesher::Adaptive; },
      [](O& o, bool adaptive) {
        o.surface.remesher = adaptive ? Remesher::Adaptive : Remesher::Cgal;
      }));
  s.push_back(two_way(
      "surface", "SurfaceOptions::method", "smooth", "paper",
      "smooth (ours: embedded, smooth) | paper (the paper's chain from the topological "
      "embedding: remesh, Taubin, constant-pressure mass springs; may self-intersect)",
      [](const O& o) { return o.surface.method == SurfaceMethod::Smooth; },
      [](O& o, bool smooth) {
        o.surface.method = smooth ? SurfaceMethod::Smooth : SurfaceMethod::Paper;
      }));
  s.push_back(number(
      "subdivisions", "SurfaceOptions::subdivisions", 0, 3, true, false,
      "Loop subdivision levels after smoothing (each: 4x the faces; the steps before work "
      "coarser)",
      [](const O& o) { return double(o.surface.subdivisions); },
      [](O& o, double v) { o.surface.subdivisions = static_cast<int>(v); }));
  s.push_back(number(
      "anisotropic", "SurfaceOptions::anisotropic_iterations", 0, 20, true, false,
      "Taubin 2001 anisotropic smoothing rounds after the rest (0 = off)",
      [](const O& o) { return double(o.surface.anisotropic_iterations); },
      [](O& o, double v) { o.surface.anisotropic_iterations = static_cast<int>(v); }));
  s.push_back(limit("max_points", "PipelineLimits::max_points",
                    "Most input points over all strokes", &PipelineLimits::max_points,
                    &PrepareOptions::max_total_points));
  s.push_back(limit("max_strokes", "PipelineLimits::max_strokes", "Most input strokes",
                    &PipelineLimits::max_strokes, &PrepareOptions::max_strokes));
  s.push_back(limit("max_endpoints", "PipelineLimits::max_endpoints", "Most open-stroke ends",
                    &PipelineLimits::max_endpoints));
  s.push_back(limit("max_triangles", "PipelineLimits::max_triangles", "Most triangles in the mesh",
                    &PipelineLimits::max_triangles));
  return s;
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}
}  // namespace

const std::vector<OptionSpec>& pipeline_option_specs() {
  static const std::vector<OptionSpec> specs = make_specs();
  return specs;
}

const OptionSpec& pipeline_option_spec(const std::string& name) {
  for (const OptionSpec& s : pipeline_option_specs())
    if (s.name == name) return s;
  throw std::out_of_range("no pipeline option named '" + name + "'");
}

std::string in_app_terms(std::string message,
                         const std::function<std::string(const OptionSpec&)>& app_name) {
  for (const OptionSpec& s : pipeline_option_specs())
    if (const std::string app = app_name(s); !app.empty()) replace_all(message, s.field, app);
  return message;
}

}  // namespace smoothsketch
