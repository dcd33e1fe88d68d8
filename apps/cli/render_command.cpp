// `smoothsketch render`: not built yet.
#include <iostream>

#include "cli/commands.hpp"

namespace smoothsketch::cli {

void add_render_command(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("render", "(not available yet)");
  cmd->callback([&action] {
    action = [] {
      std::cerr << "smoothsketch: 'render' is not available yet\n";
      return int(kUsage);
    };
  });
}

}  // namespace smoothsketch::cli
