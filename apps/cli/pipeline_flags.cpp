// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/pipeline_flags.hpp"

#include <algorithm>

namespace smoothsketch::cli {

std::string flag_name(const OptionSpec& spec) {
  std::string flag = "--" + spec.name;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

std::string in_cli_terms(const std::string& message) { return in_app_terms(message, flag_name); }

void PipelineFlags::add(CLI::App* cmd, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const OptionSpec& spec = pipeline_option_spec(name);
    CLI::Option* option = nullptr;
    if (spec.is_choice()) {
      auto& value = choices_[name] = std::make_unique<std::string>(spec.default_choice());
      option =
          cmd->add_option(flag_name(spec), *value, spec.help)->check(CLI::IsMember(spec.choices));
    } else if (spec.integer) {
      auto& value = integers_[name] =
          std::make_unique<long long>(static_cast<long long>(spec.default_number()));
      option = cmd->add_option(flag_name(spec), *value, spec.help)
                   ->check(CLI::Range(spec.min, spec.max));
    } else {
      auto& value = numbers_[name] = std::make_unique<double>(spec.default_number());
      option = cmd->add_option(flag_name(spec), *value, spec.help)
                   ->check(CLI::Range(spec.min, spec.max));
    }
    option->capture_default_str();
  }
}

void PipelineFlags::apply(PipelineOptions& options) const {
  for (const auto& [name, value] : numbers_) pipeline_option_spec(name).set_number(options, *value);
  for (const auto& [name, value] : integers_)
    pipeline_option_spec(name).set_number(options, static_cast<double>(*value));
  for (const auto& [name, value] : choices_) pipeline_option_spec(name).set_choice(options, *value);
}

}  // namespace smoothsketch::cli
