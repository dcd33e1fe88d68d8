// SPDX-License-Identifier: GPL-3.0-or-later
#include "server/web_root.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace smoothsketch::server {

namespace fs = std::filesystem;

std::string find_web_root(const std::string& explicit_dir, const std::string& argv0) {
  std::error_code ec;
  if (!explicit_dir.empty())  // asked for: that one or none
    return fs::is_regular_file(fs::path(explicit_dir) / "index.html", ec)
               ? fs::weakly_canonical(explicit_dir, ec).string()
               : "";
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("SMOOTHSKETCH_WEB_ROOT"); env && *env)
    candidates.push_back(env);
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) exe = fs::absolute(argv0, ec);
  const fs::path dir = exe.parent_path();
  candidates.push_back(dir / "smoothsketch-web");
  candidates.push_back(dir / ".." / "share" / "smoothsketch" / "web");
  for (const fs::path& c : candidates)
    if (fs::is_regular_file(c / "index.html", ec)) return fs::weakly_canonical(c, ec).string();
  return {};
}

}  // namespace smoothsketch::server
