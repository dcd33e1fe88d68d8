// `smoothsketch complete`: not built yet.
#include <iostream>

#include "cli/commands.hpp"

namespace smoothsketch::cli {

void add_complete_command(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("complete", "(not available yet)");
  cmd->callback([&action] {
    action = [] {
      std::cerr << "smoothsketch: 'complete' is not available yet\n";
      return int(kUsage);
    };
  });
}

}  // namespace smoothsketch::cli
