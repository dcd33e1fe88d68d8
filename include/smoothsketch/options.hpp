// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline's settings as one table (name, default, range, help): the command line builds its
// flags and the web API its parameters from it, so each is written once. Defaults are the
// option structs' own (PipelineOptions{}).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "smoothsketch/pipeline.hpp"

namespace smoothsketch {

struct OptionSpec {
  // snake_case; the web API's parameter, and the command line's flag with '-' for '_'.
  std::string name;
  std::string field;  // the library's name, as messages say it: "SurfaceOptions::resolution"
  std::string help;
  bool web_api = false;  // the web API takes it as a parameter
  // A number: its range, whole numbers only when `integer`. Empty `choices` means a number.
  double min = 0, max = 0;
  bool integer = false;
  std::vector<std::string> choices;  // a choice: its accepted names
  std::function<double(const PipelineOptions&)> number;
  std::function<void(PipelineOptions&, double)> set_number;
  std::function<std::string(const PipelineOptions&)> choice;
  std::function<bool(PipelineOptions&, const std::string&)> set_choice;  // false: not a name

  bool is_choice() const { return !choices.empty(); }
  double default_number() const { return number(PipelineOptions{}); }
  std::string default_choice() const { return choice(PipelineOptions{}); }
};

const std::vector<OptionSpec>& pipeline_option_specs();
const OptionSpec& pipeline_option_spec(const std::string& name);  // throws std::out_of_range

// `message` with every option field it names ("PipelineLimits::max_points") replaced by
// `app_name(spec)`, or left as it is where that is empty (the app has no setting for it).
std::string in_app_terms(std::string message,
                         const std::function<std::string(const OptionSpec&)>& app_name);

}  // namespace smoothsketch
