// SPDX-License-Identifier: GPL-3.0-or-later
// Where the built web app (apps/web, bundled by npm at build time) lives.
#pragma once
#include <string>

namespace smoothsketch::server {

// `explicit_dir` when given (empty if it has no index.html); otherwise the first directory
// holding index.html among $SMOOTHSKETCH_WEB_ROOT, <exe dir>/smoothsketch-web (the build tree),
// <exe dir>/../share/smoothsketch/web (installed). Empty when none has it.
std::string find_web_root(const std::string& explicit_dir, const std::string& argv0);

}  // namespace smoothsketch::server
