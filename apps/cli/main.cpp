// SPDX-License-Identifier: GPL-3.0-or-later
// smoothsketch: command-line front end over the library. Each subcommand is one file.
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  using namespace smoothsketch::cli;
  CLI::App app{
      "smoothsketch: smooth closed 3D surfaces from drawings of visible contours "
      "(Karpenko & Hughes 2006)"};
  app.set_version_flag("--version", std::string("smoothsketch ") + SMOOTHSKETCH_VERSION);
  app.require_subcommand(1);
  Action action;
  add_mesh_command(app, action);
  add_complete_command(app, action);
  add_eval_command(app, action);
  add_render_command(app, action);
  add_serve_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : kUsage;
  }
  keep_freed_memory();
  try {
    return action ? action() : kUsage;
  } catch (const std::exception& e) {
    std::cerr << "smoothsketch: internal error: " << e.what() << "\n";
    return kFailure;
  } catch (...) {  // e.g. a CGAL precondition not derived from std::exception
    std::cerr << "smoothsketch: internal error: unknown exception\n";
    return kFailure;
  }
}
