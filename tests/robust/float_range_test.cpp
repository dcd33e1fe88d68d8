// SPDX-License-Identifier: GPL-3.0-or-later
// PLY, STL and GLB store 32-bit floats: a coordinate beyond their range is refused with a message
// naming the vertex and the format, and no file is written; OBJ keeps doubles.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "smoothsketch/error.hpp"
#include "smoothsketch/mesh_io.hpp"

using namespace smoothsketch;
namespace fs = std::filesystem;

namespace {

TriMesh tetrahedron(double scale) {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {scale, 0, 0}, {0, scale, 0}, {0, 0, scale}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class FloatRange : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("smoothsketch_float_range_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(FloatRange, BeyondFloatIsRefusedNamingVertexAndFormatAndNothingIsWritten) {
  TriMesh m = tetrahedron(1);
  m.vertices[2][1] = 5e38;  // vertex 2, y
  for (const char* ext : {"ply", "stl", "glb"}) {
    SCOPED_TRACE(ext);
    const fs::path out = dir_ / (std::string("m.") + ext);
    try {
      write_mesh(m, out.string());
      ADD_FAILURE() << "written";
    } catch (const IoError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("vertex 2 has y = 5e+38"), std::string::npos) << what;
      std::string upper = ext;
      for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      EXPECT_NE(what.find("which a " + upper + " file cannot store"), std::string::npos) << what;
      EXPECT_NE(what.find(out.string()), std::string::npos) << what;
    }
    EXPECT_FALSE(fs::exists(out));
    // An existing file is left as it was.
    { std::ofstream(out) << "keep\n"; }
    EXPECT_THROW(write_mesh(m, out.string()), IoError);
    EXPECT_EQ(slurp(out), "keep\n");
    // No temporary file is left beside it either.
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
    EXPECT_EQ(files, 1);
    fs::remove(out);
  }
  // In memory too (the server's exports).
  EXPECT_THROW(encode_mesh(m, "ply"), IoError);
  // Not finite is refused the same way.
  m.vertices[2][1] = NAN;
  EXPECT_THROW(encode_mesh(m, "glb"), IoError);
  // OBJ stores doubles: written.
  m.vertices[2][1] = 5e38;
  write_mesh(m, (dir_ / "m.obj").string());
  EXPECT_NE(slurp(dir_ / "m.obj").find("5e+38"), std::string::npos);
}

TEST_F(FloatRange, LargestFloatAndTinyValuesAreWritten) {
  // Exactly at the edge of float range: stored; 1e-50 flushes to 0 (documented).
  TriMesh m = tetrahedron(3.4e38);
  m.vertices[0] = {1e-50, -1e-50, 0};
  const std::string ply = encode_mesh(m, "ply");
  const std::size_t body = ply.find("end_header\n") + std::strlen("end_header\n");
  float xyz[3];
  std::memcpy(xyz, ply.data() + body, sizeof xyz);
  EXPECT_EQ(xyz[0], 0.0f);
  std::memcpy(xyz, ply.data() + body + 12, sizeof xyz);  // vertex 1
  EXPECT_FLOAT_EQ(xyz[0], 3.4e38f);
  EXPECT_TRUE(std::isfinite(xyz[0]));
  EXPECT_NO_THROW(encode_mesh(m, "stl"));
  EXPECT_NO_THROW(encode_mesh(m, "glb"));
}
