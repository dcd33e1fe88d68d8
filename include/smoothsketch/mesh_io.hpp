// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh files: OBJ, PLY (binary), STL (binary), GLB; chosen by extension, written atomically.
#pragma once
#include <cstddef>
#include <string>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch {

// Writes to a temporary file beside `path` and renames it over `path` only on success.
// Throws smoothsketch::Error for an unknown extension or an I/O failure. OBJ keeps full double
// precision; PLY, STL and GLB store 32-bit floats: a coordinate beyond their range (|x| > 3.4e38,
// or not finite) throws IoError naming the vertex and the format (nothing is written), and a
// coordinate below ~1.2e-38 loses precision (below ~1.4e-45 it is written as 0).
void write_mesh(const TriMesh& mesh, const std::string& path);
TriMesh read_mesh(const std::string& path);  // OBJ or PLY (ascii/binary)
bool is_supported_mesh_extension(const std::string& path);
// Encodes to bytes in memory (format "obj", "ply", "stl", "glb").
std::string encode_mesh(const TriMesh& mesh, const std::string& format);
// A coordinate as the 32-bit float PLY, STL, GLB (and the server's JSON reply) store; throws
// IoError naming the vertex, the axis and `format` when it is beyond float range or not finite.
float checked_float(
    double v, std::size_t vertex, int axis, const std::string& format,
    const std::string& hint = "write .obj (full double precision) or scale the drawing down");
// Atomic write of arbitrary bytes.
void write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace smoothsketch
