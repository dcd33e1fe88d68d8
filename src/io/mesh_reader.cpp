// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh reading for `smoothsketch eval` and `render`: OBJ (v / f, polygons fanned) and PLY
// (ascii, binary little / big endian).
#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

#include "smoothsketch/error.hpp"
#include "smoothsketch/mesh_io.hpp"

namespace smoothsketch {

namespace {
std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open mesh file '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void add_polygon(TriMesh& m, const std::vector<long long>& poly, const std::string& path) {
  if (poly.size() < 3) throw IoError("mesh '" + path + "': a face has fewer than 3 vertices");
  for (long long i : poly)
    if (i < 0 || i >= static_cast<long long>(m.vertices.size()))
      throw IoError("mesh '" + path + "': a face refers to vertex " + std::to_string(i) +
                    " which does not exist");
  for (size_t k = 1; k + 1 < poly.size(); ++k)
    m.faces.push_back(
        {static_cast<int>(poly[0]), static_cast<int>(poly[k]), static_cast<int>(poly[k + 1])});
}

TriMesh read_obj(const std::string& text, const std::string& path) {
  TriMesh m;
  std::istringstream in(text);
  std::string line;
  std::vector<std::vector<long long>> faces;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Vec3 p{};
      if (!(ls >> p[0] >> p[1] >> p[2]))
        throw IoError("mesh '" + path + "': bad vertex line '" + line + "'");
      m.vertices.push_back(p);
    } else if (tag == "f") {
      std::vector<long long> poly;
      std::string tok;
      while (ls >> tok) {
        const long long i = std::stoll(tok.substr(0, tok.find('/')));
        poly.push_back(i < 0 ? static_cast<long long>(m.vertices.size()) + i : i - 1);
      }
      faces.push_back(poly);
    }
  }
  for (const auto& f : faces) add_polygon(m, f, path);
  return m;
}

struct PlyProperty {
  std::string name, type, count_type;  // count_type non-empty for lists
};
struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> props;
};

size_t type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  throw IoError("PLY: unknown property type '" + t + "'");
}

// The value of type T whose bytes (in the machine's order) start at b.
template <class T>
double as(const unsigned char* b) {
  T v;
  std::memcpy(&v, b, sizeof(T));
  return static_cast<double>(v);
}

class BinaryReader {
 public:
  BinaryReader(const std::string& d, size_t pos, bool big, const std::string& path)
      : d_(d), pos_(pos), big_(big), path_(path) {}
  double read(const std::string& t) {
    const size_t n = type_size(t);
    if (pos_ + n > d_.size()) throw IoError("mesh '" + path_ + "': the PLY data ends early");
    unsigned char b[8];
    std::memcpy(b, d_.data() + pos_, n);
    pos_ += n;
    if (big_ != (std::endian::native == std::endian::big)) std::reverse(b, b + n);
    if (t == "char" || t == "int8") return as<int8_t>(b);
    if (t == "uchar" || t == "uint8") return as<uint8_t>(b);
    if (t == "short" || t == "int16") return as<int16_t>(b);
    if (t == "ushort" || t == "uint16") return as<uint16_t>(b);
    if (t == "int" || t == "int32") return as<int32_t>(b);
    if (t == "uint" || t == "uint32") return as<uint32_t>(b);
    if (t == "float" || t == "float32") return as<float>(b);
    return as<double>(b);
  }

 private:
  const std::string& d_;
  size_t pos_;
  bool big_;
  const std::string& path_;
};

TriMesh read_ply(const std::string& data, const std::string& path) {
  const size_t end = data.find("end_header");
  if (end == std::string::npos) throw IoError("mesh '" + path + "': PLY header has no end_header");
  size_t body = data.find('\n', end);
  if (body == std::string::npos) throw IoError("mesh '" + path + "': PLY header is cut off");
  ++body;
  std::istringstream hs(data.substr(0, end));
  std::string line, format;
  std::vector<PlyElement> elements;
  while (std::getline(hs, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "format")
      ls >> format;
    else if (tag == "element") {
      PlyElement e;
      ls >> e.name >> e.count;
      elements.push_back(e);
    } else if (tag == "property" && !elements.empty()) {
      PlyProperty p;
      std::string t;
      ls >> t;
      if (t == "list") {
        ls >> p.count_type >> p.type >> p.name;
      } else {
        p.type = t;
        ls >> p.name;
      }
      elements.back().props.push_back(p);
    }
  }
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throw IoError("mesh '" + path + "': unsupported PLY format '" + format + "'");
  TriMesh m;
  std::vector<std::vector<long long>> faces;
  std::istringstream as(format == "ascii" ? data.substr(body) : std::string());
  BinaryReader br(data, body, format == "binary_big_endian", path);
  auto value = [&](const std::string& t) {
    if (format != "ascii") return br.read(t);
    double v;
    if (!(as >> v)) throw IoError("mesh '" + path + "': the PLY data ends early");
    return v;
  };
  for (const PlyElement& e : elements) {
    for (size_t i = 0; i < e.count; ++i) {
      Vec3 p{};
      std::vector<long long> poly;
      for (const PlyProperty& pr : e.props) {
        if (!pr.count_type.empty()) {
          const auto n = static_cast<long long>(value(pr.count_type));
          std::vector<long long> list;
          for (long long k = 0; k < n; ++k) list.push_back(static_cast<long long>(value(pr.type)));
          if (e.name == "face" && (pr.name == "vertex_indices" || pr.name == "vertex_index"))
            poly = list;
        } else {
          const double v = value(pr.type);
          if (e.name == "vertex") {
            if (pr.name == "x") p[0] = v;
            if (pr.name == "y") p[1] = v;
            if (pr.name == "z") p[2] = v;
          }
        }
      }
      if (e.name == "vertex") m.vertices.push_back(p);
      if (e.name == "face") faces.push_back(poly);
    }
  }
  for (const auto& f : faces) add_polygon(m, f, path);
  return m;
}
}  // namespace

TriMesh read_mesh(const std::string& path) {
  std::string ext = path.substr(
      path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  const std::string data = read_all(path);
  TriMesh m;
  try {
    if (ext == ".obj")
      m = read_obj(data, path);
    else if (ext == ".ply")
      m = read_ply(data, path);
    else
      throw IoError("cannot read '" + path + "': mesh input must be .obj or .ply");
  } catch (const std::invalid_argument&) {
    throw IoError("mesh '" + path + "': a number cannot be read");
  } catch (const std::out_of_range&) {
    throw IoError("mesh '" + path + "': a number is out of range");
  }
  if (m.faces.empty()) throw IoError("mesh '" + path + "' has no faces");
  return m;
}

}  // namespace smoothsketch
