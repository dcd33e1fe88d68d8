// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the built CLI (SMOOTHSKETCH_CLI) in a child process and captures its exit code and output.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace smoothsketch::testing {

struct CliResult {
  int exit_code = -1;  // -1: killed by a signal (a crash)
  int signal = 0;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
inline bool contains_ci(const std::string& hay, const std::string& needle) {
  return lower(hay).find(lower(needle)) != std::string::npos;
}

// A fresh empty directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::string name = "smoothsketch-" + tag + "-" + std::to_string(::getpid()) + "-" +
                       std::to_string(counter()++);
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::filesystem::path path_;
};

inline CliResult run_cli(const std::vector<std::string>& args) {
  TempDir io("cli-io");
  std::string cmd = shell_quote(SMOOTHSKETCH_CLI);
  for (const std::string& a : args) {
    cmd += ' ';
    cmd += shell_quote(a);
  }
  cmd += " >";
  cmd += shell_quote((io / "out").string());
  cmd += " 2>";
  cmd += shell_quote((io / "err").string());
  cmd += " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  if (status != -1 && WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
    // The shell reports a child killed by signal N as 128 + N.
    if (r.exit_code > 128) {
      r.signal = r.exit_code - 128;
      r.exit_code = -1;
    }
  } else if (status != -1 && WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  r.out = slurp(io / "out");
  r.err = slurp(io / "err");
  return r;
}

// Writes a sketch with one closed circle of `n` points (centre (c, c), radius r, counter-
// clockwise on screen), each point `repeat` times; fast enough for 10^6 points.
inline void write_circle_json(const std::filesystem::path& path, double c, double r, std::size_t n,
                              int repeat = 1) {
  std::string s =
      R"({"format":"smoothsketch-strokes","version":1,"strokes":[{"closed":true,"points":[)";
  s.reserve(n * repeat * 40 + 128);
  char buf[64];
  const auto num = [&](double v) {
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    s.append(buf, res.ptr);
  };
  for (std::size_t k = 0; k < n; ++k)
    for (int rep = 0; rep < repeat; ++rep) {
      const double a = 2 * M_PI * double(k) / double(n);
      if (k + rep) s += ',';
      s += '[';
      num(c + r * std::cos(a));
      s += ',';
      num(c - r * std::sin(a));
      s += ']';
    }
  s += "]}]}";
  std::ofstream(path, std::ios::binary) << s;
}

// The "v x y z" lines of an OBJ file (the mesh reader of the io stage may be a placeholder).
inline std::vector<std::array<double, 3>> obj_vertices(const std::filesystem::path& path) {
  std::vector<std::array<double, 3>> v;
  std::istringstream in(slurp(path));
  std::string tag;
  for (std::string line; std::getline(in, line);) {
    std::istringstream l(line);
    std::array<double, 3> p{};
    if (l >> tag && tag == "v" && l >> p[0] >> p[1] >> p[2]) v.push_back(p);
  }
  return v;
}

// Files in `dir` (names only), sorted.
inline std::vector<std::string> list_files(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  if (!std::filesystem::is_directory(dir)) return names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace smoothsketch::testing
