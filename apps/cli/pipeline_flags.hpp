// SPDX-License-Identifier: GPL-3.0-or-later
// The library's option table (smoothsketch/options.hpp) as a subcommand's flags: `--name` with
// '-' for '_', with the table's help, default and range.
#pragma once
#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "smoothsketch/options.hpp"

namespace smoothsketch::cli {

// The flag of an option: "--time-limit" for time_limit.
std::string flag_name(const OptionSpec& spec);

// Library messages with each option field said as its flag.
std::string in_cli_terms(const std::string& message);

class PipelineFlags {
 public:
  // Adds the named options of the table to `cmd`.
  void add(CLI::App* cmd, const std::vector<std::string>& names);
  // `options` with every added option set as given (its default where not given).
  void apply(PipelineOptions& options) const;

 private:
  // Stable storage for CLI11, one per added option.
  std::map<std::string, std::unique_ptr<double>> numbers_;
  std::map<std::string, std::unique_ptr<long long>> integers_;
  std::map<std::string, std::unique_ptr<std::string>> choices_;
};

}  // namespace smoothsketch::cli
