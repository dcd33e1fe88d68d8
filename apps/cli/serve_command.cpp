// SPDX-License-Identifier: GPL-3.0-or-later
// `smoothsketch serve`: runs smoothsketch-serve (apps/server), installed beside this executable,
// with the same arguments; it parses them (and answers --help) itself.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <system_error>
#include <vector>

#include "cli/commands.hpp"

namespace smoothsketch::cli {

namespace {
int exec_server(const std::string& argv0, const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) exe = fs::absolute(argv0, ec);
  const std::string server = (exe.parent_path() / "smoothsketch-serve").string();
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(server.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::cout.flush();
  ::execv(server.c_str(), argv.data());
  const int error = errno;
  std::cerr << "smoothsketch: cannot start the web server " << server << ": "
            << std::strerror(error) << "\n";
  return kFailure;
}
}  // namespace

void add_serve_command(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("serve",
                                     "Serve the web app and the JSON API (POST /api/mesh, "
                                     "/api/complete); `serve --help` for its options");
  // Everything after `serve` goes to the server as it is, --help included.
  cmd->prefix_command();
  cmd->set_help_flag();
  const std::string argv0 = app.get_name();
  cmd->callback([&action, cmd, argv0] {
    action = [args = cmd->remaining(), argv0] { return exec_server(argv0, args); };
  });
}

}  // namespace smoothsketch::cli
