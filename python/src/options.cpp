// SPDX-License-Identifier: GPL-3.0-or-later
#include "options.hpp"

#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <sstream>

#include "smoothsketch/error.hpp"
#include "smoothsketch/options.hpp"

namespace smoothsketch::python {

namespace nb = nanobind;

namespace {
std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

const OptionSpec& spec_named(const std::string& name) {
  for (const OptionSpec& s : pipeline_option_specs())
    if (s.name == name) return s;
  throw Error("there is no option '" + name + "'");
}
}  // namespace

nb::list option_table() {
  nb::list out;
  for (const OptionSpec& s : pipeline_option_specs()) {
    nb::dict d;
    d["name"] = s.name;
    d["help"] = s.help;
    if (s.is_choice()) {
      d["default"] = s.default_choice();
      d["choices"] = s.choices;
    } else {
      if (s.integer)
        d["default"] = nb::int_(static_cast<long long>(s.default_number()));
      else
        d["default"] = s.default_number();
      d["min"] = s.min;
      d["max"] = s.max;
      d["integer"] = s.integer;
    }
    out.append(d);
  }
  return out;
}

PipelineOptions pipeline_options(const OptionNumbers& numbers, const OptionChoices& choices) {
  PipelineOptions opt;
  for (const auto& [name, value] : numbers) {
    const OptionSpec& spec = spec_named(name);
    if (spec.is_choice()) throw Error(name + " takes a name, not the number " + number_text(value));
    if (!(value >= spec.min && value <= spec.max))
      throw Error(name + " must be in [" + number_text(spec.min) + ", " + number_text(spec.max) +
                  "], got " + number_text(value));
    if (spec.integer && value != std::floor(value))
      throw Error(name + " must be a whole number, got " + number_text(value));
    spec.set_number(opt, value);
  }
  for (const auto& [name, value] : choices) {
    const OptionSpec& spec = spec_named(name);
    if (!spec.is_choice()) throw Error(name + " takes a number, not '" + value + "'");
    if (!spec.set_choice(opt, value)) {
      std::string names;
      for (const std::string& c : spec.choices) names += (names.empty() ? "'" : ", '") + c + "'";
      throw Error(name + " must be one of " + names + ", got '" + value + "'");
    }
  }
  return opt;
}

}  // namespace smoothsketch::python
