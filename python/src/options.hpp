// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline's options table (smoothsketch/options.hpp) as the package's keyword arguments:
// the table for the Python layer, which makes mesh()'s signature from it, and the arguments
// given, checked against it.
#pragma once
#include <nanobind/nanobind.h>

#include <map>
#include <string>

#include "smoothsketch/pipeline.hpp"

namespace smoothsketch::python {

using OptionNumbers = std::map<std::string, double>;
using OptionChoices = std::map<std::string, std::string>;

// One dict per option: name, default, help, and min, max, integer or choices.
nanobind::list option_table();

// The options given by name, each checked as the CLI checks its flag (range, whole number,
// choice names); Error names the keyword argument at fault.
PipelineOptions pipeline_options(const OptionNumbers& numbers, const OptionChoices& choices);

}  // namespace smoothsketch::python
