// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothsketch/option_names.hpp"

#include <array>

namespace smoothsketch {

namespace {
struct OptionName {
  const char* library;
  const char* command_line;  // "" when the command line has no flag for it
  const char* web_api;       // "" when the web API has no parameter for it
  const char* python;        // the keyword argument of smoothsketch.mesh
};

constexpr std::array<OptionName, 8> kOptionNames{{
    {"PipelineLimits::max_points", "--max-points", "", "max_points"},
    {"PipelineLimits::max_strokes", "--max-strokes", "", "max_strokes"},
    {"PipelineLimits::max_endpoints", "--max-endpoints", "", "max_endpoints"},
    {"PipelineLimits::max_triangles", "--max-triangles", "", "max_triangles"},
    {"PipelineOptions::time_limit_seconds", "--time-limit", "", "time_limit"},
    {"PipelineOptions::alternative", "--alternative", "alternative", "alternative"},
    {"SurfaceOptions::resolution", "--resolution", "resolution", "resolution"},
    {"PrepareOptions::orient", "--orient", "orient", "orient"},
}};

const char* app_name(const OptionName& n, OptionWording wording) {
  switch (wording) {
    case OptionWording::CommandLine: return n.command_line;
    case OptionWording::WebApi: return n.web_api;
    case OptionWording::Python: return n.python;
  }
  return "";
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}
}  // namespace

std::string in_app_terms(std::string message, OptionWording wording) {
  for (const OptionName& n : kOptionNames) {
    const std::string app = app_name(n, wording);
    if (!app.empty()) replace_all(message, n.library, app);
  }
  return message;
}

}  // namespace smoothsketch
