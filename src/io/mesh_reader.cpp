// Placeholder: mesh reading (OBJ, PLY) for `smoothsketch eval` is built with the eval stage.
#include "smoothsketch/error.hpp"
#include "smoothsketch/mesh_io.hpp"

namespace smoothsketch {
TriMesh read_mesh(const std::string& path) { throw IoError("reading meshes is not supported yet: " + path); }
}  // namespace smoothsketch
