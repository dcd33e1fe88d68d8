// SPDX-License-Identifier: GPL-3.0-or-later
// `smoothsketch serve`: the single-page app and the JSON API from one process (cpp-httplib).
#pragma once
#include <string>

#include "server/api.hpp"

namespace smoothsketch::server {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;       // 0: any free port (printed on stdout)
  std::string web_root;  // empty: found next to the executable (see web_root.hpp)
  size_t max_body_bytes = 16u << 20;
  int max_concurrent = 2;  // meshes at once; more get 503 + Retry-After (completion: 2x, min 4)
  ApiLimits limits;
};

// Serves until SIGINT / SIGTERM. Returns the process exit code.
int run_server(const ServerOptions& options, const std::string& argv0);

}  // namespace smoothsketch::server
