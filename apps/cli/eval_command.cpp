// `smoothsketch eval`: not built yet.
#include <iostream>

#include "cli/commands.hpp"

namespace smoothsketch::cli {

void add_eval_command(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("eval", "(not available yet)");
  cmd->callback([&action] {
    action = [] {
      std::cerr << "smoothsketch: 'eval' is not available yet\n";
      return int(kUsage);
    };
  });
}

}  // namespace smoothsketch::cli
