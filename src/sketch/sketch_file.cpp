// SPDX-License-Identifier: GPL-3.0-or-later
// Reading a sketch file, the format chosen by its extension.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "smoothsketch/error.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {
namespace {
constexpr std::uintmax_t kMaxFileBytes = 256u << 20;  // larger sketch files are rejected

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}
}  // namespace

Sketch read_sketch_file(const std::string& path) { return read_sketch_file(path, Deadline()); }

Sketch read_sketch_file(const std::string& path, const Deadline& deadline) {
  const std::string text = read_drawing_file_text(path, deadline);
  return lower_extension(path) == "json" ? read_sketch_json(text, deadline)
                                         : read_sketch_svg(text, deadline);
}

std::string read_drawing_file_text(const std::string& path, const Deadline& deadline) {
  const std::string ext = lower_extension(path);
  if (ext != "json" && ext != "svg")
    throw IoError("cannot tell the format of '" + path + "' from its extension", -1, -1,
                  "use a .json (smoothsketch-strokes) or .svg file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read sketch file '" + path + "': " + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uintmax_t>(in.tellg());
  if (size > kMaxFileBytes) throw LimitError("sketch file '" + path + "' is larger than 256 MiB");
  in.seekg(0);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (!in) throw IoError("cannot read sketch file '" + path + "'");
  deadline.check("reading the sketch file");
  return text;
}

}  // namespace smoothsketch
