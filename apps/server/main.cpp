// SPDX-License-Identifier: GPL-3.0-or-later
// smoothsketch-serve: the web app and its JSON API, as its own executable so that the
// command-line tool does not load the HTTP stack (cpp-httplib links OpenSSL and brotli: ~4 ms
// of start-up on every `smoothsketch mesh`). `smoothsketch serve ARGS` runs this with ARGS.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <iostream>
#include <string>

#include "server/server.hpp"

int main(int argc, char** argv) {
  using smoothsketch::server::ServerOptions;
  ServerOptions o;
  double max_body_mb = 16;
  CLI::App app{"smoothsketch serve: the web app and the JSON API (POST /api/mesh, /api/complete)",
               "smoothsketch serve"};
  app.add_option("--port", o.port, "TCP port; 0 picks a free one (printed)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--host", o.host, "Address to listen on (loopback by default)");
  app.add_option("--web-root", o.web_root,
                 "Directory of the built web app (default: next to the executable)");
  app.add_option("--max-body-mb", max_body_mb, "Largest request body accepted, in MiB")
      ->check(CLI::Range(0.001, 1024.0));
  app.add_option("--max-concurrent", o.max_concurrent, "Drawings meshed at once; more get 503")
      ->check(CLI::Range(1, 64));
  app.add_option("--time-limit", o.limits.time_limit_seconds, "Seconds allowed per request")
      ->check(CLI::Range(0.1, 600.0));
  app.add_option("--max-resolution", o.limits.max_resolution,
                 "Largest mesh resolution a request may ask for")
      ->check(CLI::Range(0.1, 8.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;  // the CLI's kUsage
  }
  o.max_body_bytes = static_cast<size_t>(max_body_mb * (1 << 20));
  try {
    return smoothsketch::server::run_server(o, argv[0]);
  } catch (const std::exception& e) {
    std::cerr << "smoothsketch serve: internal error: " << e.what() << "\n";
    return 1;
  }
}
