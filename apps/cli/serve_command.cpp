// `smoothsketch serve`: the web app and its JSON API (apps/server).
#include <memory>

#include "cli/commands.hpp"
#include "server/server.hpp"

namespace smoothsketch::cli {

void add_serve_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<server::ServerOptions>();
  auto max_body_mb = std::make_shared<double>(16);
  CLI::App* cmd = app.add_subcommand("serve", "Serve the web app and the JSON API (POST /api/mesh, /api/complete)");
  cmd->add_option("--port", o->port, "TCP port; 0 picks a free one (printed)")->check(CLI::Range(0, 65535));
  cmd->add_option("--host", o->host, "Address to listen on (loopback by default)");
  cmd->add_option("--web-root", o->web_root, "Directory of the built web app (default: next to the executable)");
  cmd->add_option("--max-body-mb", *max_body_mb, "Largest request body accepted, in MiB")->check(CLI::Range(0.001, 1024.0));
  cmd->add_option("--max-concurrent", o->max_concurrent, "Drawings meshed at once; more get 503")->check(CLI::Range(1, 64));
  cmd->add_option("--time-limit", o->limits.time_limit_seconds, "Seconds allowed per request")->check(CLI::Range(0.1, 600.0));
  cmd->add_option("--max-resolution", o->limits.max_resolution, "Largest mesh resolution a request may ask for")
      ->check(CLI::Range(0.1, 8.0));
  const std::string argv0 = app.get_name();
  cmd->callback([&action, o, max_body_mb, argv0] {
    action = [o, max_body_mb, argv0] {
      o->max_body_bytes = static_cast<size_t>(*max_body_mb * (1 << 20));
      return server::run_server(*o, argv0);
    };
  });
}

}  // namespace smoothsketch::cli
