// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothsketch/mesh_io.hpp"

#include <unistd.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "smoothsketch/error.hpp"
#include "vertex_normals.hpp"

namespace smoothsketch {

// A cast beyond float range is undefined and would write inf; tiny values may lose precision
// or flush to 0, which is fine.
float checked_float(double v, std::size_t vertex, int axis, const std::string& format,
                    const std::string& hint) {
  if (std::isfinite(v) && std::fabs(v) <= static_cast<double>(std::numeric_limits<float>::max()))
    return static_cast<float>(v);
  char value[32];
  std::snprintf(value, sizeof value, "%.6g", v);
  throw IoError("vertex " + std::to_string(vertex) + " has " + "xyz"[axis] + " = " + value +
                    ", which a " + format + " cannot store (32-bit floats: |value| <= 3.4e38)",
                -1, -1, hint);
}

std::string encode_glb(const TriMesh& mesh);  // glb_writer.cpp

namespace {
std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext.empty() ? ext : ext.substr(1);
}

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// std::to_chars, not a stream: iostreams formatting of large meshes costs as much as a pipeline
// stage (docs/performance.md). Same text (shortest %g form at 9 significant digits).
void append_number(std::string& out, double v) {
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9).ptr);
}
void append_number(std::string& out, int v) {
  char buf[16];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string encode_obj(const TriMesh& m) {
  std::string out = "# smoothsketch\n";
  // A number at 9 digits is at most 16 characters, an index below 1M at most 6: no regrowth.
  out.reserve(out.size() + 120 * m.vertices.size() + 48 * m.faces.size());
  for (const Vec3& v : m.vertices) {
    out += 'v';
    for (double c : v) {
      out += ' ';
      append_number(out, c);
    }
    out += '\n';
  }
  // One normal per vertex, same index: smooth shading in viewers that do not compute it.
  for (const auto& n : vertex_normals(m)) {
    out += "vn";
    for (float c : n) {
      out += ' ';
      append_number(out, static_cast<double>(c));
    }
    out += '\n';
  }
  for (const Tri& f : m.faces) {
    out += 'f';
    for (int i : f) {
      out += ' ';
      append_number(out, i + 1);
      out += "//";
      append_number(out, i + 1);
    }
    out += '\n';
  }
  return out;
}

std::string encode_ply(const TriMesh& m) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment smoothsketch\nelement vertex " +
                    std::to_string(m.vertices.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(m.faces.size()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) put(out, checked_float(m.vertices[i][k], i, k, "PLY file"));
  for (const Tri& f : m.faces) {
    put(out, static_cast<unsigned char>(3));
    for (int i : f) put(out, static_cast<int32_t>(i));
  }
  return out;
}

std::string encode_stl(const TriMesh& m) {
  std::string out(80, '\0');
  std::memcpy(out.data(), "smoothsketch binary STL", 23);
  put(out, static_cast<uint32_t>(m.faces.size()));
  for (const Tri& f : m.faces) {
    float corners[3][3];  // checked first: the normal of an out-of-range triangle is meaningless
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        corners[j][k] = checked_float(m.vertices[f[j]][k], f[j], k, "STL file");
    const Vec3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
    double u[3], v[3], n[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = b[k] - a[k];
      v[k] = c[k] - a[k];
    }
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double c3 : n) put(out, static_cast<float>(len > 0 ? c3 / len : 0));
    for (const auto& corner : corners)
      for (float x : corner) put(out, x);
    put(out, static_cast<uint16_t>(0));
  }
  return out;
}
}  // namespace

bool is_supported_mesh_extension(const std::string& path) {
  const std::string e = extension_of(path);
  return e == "obj" || e == "ply" || e == "stl" || e == "glb";
}

std::string encode_mesh(const TriMesh& mesh, const std::string& format) {
  if (format == "obj") return encode_obj(mesh);
  if (format == "ply") return encode_ply(mesh);
  if (format == "stl") return encode_stl(mesh);
  if (format == "glb") return encode_glb(mesh);
  throw Error("unknown mesh format '" + format + "'", -1, -1, "use obj, ply, stl or glb");
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmp_name = ".";
  tmp_name += target.filename().string();
  tmp_name += ".tmp-";
  tmp_name += std::to_string(::getpid());
  const std::string tmp = (dir / tmp_name).string();
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f)
      throw IoError("cannot write '" + path + "': cannot create a file in '" + dir.string() + "'");
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.flush();
    if (!f) {
      f.close();
      std::remove(tmp.c_str());
      throw IoError("cannot write '" + path + "' (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw IoError("cannot write '" + path + "': " + ec.message());
  }
}

void write_mesh(const TriMesh& mesh, const std::string& path) {
  if (!is_supported_mesh_extension(path))
    throw Error("unsupported mesh extension in '" + path + "'", -1, -1,
                "use .obj, .ply, .stl or .glb");
  std::string bytes;
  try {
    bytes = encode_mesh(mesh, extension_of(path));
  } catch (const IoError& e) {
    throw IoError("cannot write '" + path + "': " + e.message(), -1, -1,
                  e.hint());  // nothing written
  }
  write_file_atomically(path, bytes);
}

}  // namespace smoothsketch
