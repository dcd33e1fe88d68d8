// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothsketch/option_names.hpp"

#include <array>

namespace smoothsketch {

namespace {
struct OptionName {
  const char* library;
  const char* command_line;  // "" when the command line has no flag for it
  const char* web_api;       // "" when the web API has no parameter for it
};

constexpr std::array<OptionName, 8> kOptionNames{{
    {"PipelineLimits::max_points", "--max-points", ""},
    {"PipelineLimits::max_strokes", "--max-strokes", ""},
    {"PipelineLimits::max_endpoints", "--max-endpoints", ""},
    {"PipelineLimits::max_triangles", "--max-triangles", ""},
    {"PipelineOptions::time_limit_seconds", "--time-limit", ""},
    {"PipelineOptions::alternative", "--alternative", "alternative"},
    {"SurfaceOptions::resolution", "--resolution", "resolution"},
    {"PrepareOptions::orient", "--orient", "orient"},
}};

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}
}  // namespace

std::string in_app_terms(std::string message, OptionWording wording) {
  for (const OptionName& n : kOptionNames) {
    const std::string app = wording == OptionWording::CommandLine ? n.command_line : n.web_api;
    if (!app.empty()) replace_all(message, n.library, app);
  }
  return message;
}

}  // namespace smoothsketch
