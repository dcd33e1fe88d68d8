// `smoothsketch serve`: not built yet.
#include <iostream>

#include "cli/commands.hpp"

namespace smoothsketch::cli {

void add_serve_command(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("serve", "(not available yet)");
  cmd->callback([&action] {
    action = [] {
      std::cerr << "smoothsketch: 'serve' is not available yet\n";
      return int(kUsage);
    };
  });
}

}  // namespace smoothsketch::cli
