// SPDX-License-Identifier: GPL-3.0-or-later
// Each subcommand lives in its own file and registers itself on the CLI11 app.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace smoothsketch::cli {

// A registered subcommand's action, run after parsing; returns the process exit code.
using Action = std::function<int()>;

void add_mesh_command(CLI::App& app, Action& action);
void add_complete_command(CLI::App& app, Action& action);
void add_eval_command(CLI::App& app, Action& action);
void add_render_command(CLI::App& app, Action& action);
void add_serve_command(CLI::App& app, Action& action);

// For commands that run once and exit (not `serve`): freed memory is kept for reuse, not
// returned to the system (keep_freed_memory.cpp).
void keep_freed_memory();

// Exit codes (documented in the README).
enum ExitCode : int {
  kOk = 0,
  kFailure = 1,         // a check failed (eval --check) or an internal error
  kUsage = 2,           // bad command line
  kBadInput = 3,        // the drawing or file is invalid; the message names the place
  kNotCompletable = 4,  // a valid drawing that no surface can have
  kLimit = 5,           // a configured limit (size, time) was reached
  kIo = 6,              // cannot read or write a file
};

}  // namespace smoothsketch::cli
