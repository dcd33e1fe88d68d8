// SPDX-License-Identifier: GPL-3.0-or-later
// GLB (binary glTF 2.0) through tinygltf: one mesh, float positions and normals, uint32
// indices, and a plain matte material (viewers default to a dark metal without one).
#include <tiny_gltf.h>
#include <sstream>

#include "smoothsketch/error.hpp"
#include "smoothsketch/geometry.hpp"
#include "smoothsketch/mesh_io.hpp"
#include "vertex_normals.hpp"

namespace smoothsketch {

namespace {
// The one buffer's layout: positions, then normals, then indices.
struct PackedMesh {
  tinygltf::Buffer buffer;
  size_t position_bytes = 0, normal_bytes = 0;
  float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // the positions' bounds
};

PackedMesh pack_mesh(const TriMesh& mesh) {
  PackedMesh pm;
  auto& [buffer, position_bytes, normal_bytes, lo, hi] = pm;
  std::vector<unsigned char>& data = buffer.data;
  auto append = [&data](const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    data.insert(data.end(), b, b + n);
  };
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const float c = checked_float(mesh.vertices[i][k], i, k, "GLB file");
      if (i == 0 || c < lo[k]) lo[k] = c;
      if (i == 0 || c > hi[k]) hi[k] = c;
      append(&c, sizeof c);
    }
  }
  position_bytes = data.size();
  for (const auto& n : vertex_normals(mesh)) append(n.data(), sizeof n);
  normal_bytes = data.size() - position_bytes;
  for (const Tri& f : mesh.faces)
    for (int i : f) {
      const uint32_t u = static_cast<uint32_t>(i);
      append(&u, sizeof u);
    }
  return pm;
}

// Buffer views 0, 1, 2: positions, indices, normals.
void add_buffer_views(tinygltf::Model& model, const PackedMesh& pm) {
  const size_t position_bytes = pm.position_bytes, normal_bytes = pm.normal_bytes;
  const std::vector<unsigned char>& data = pm.buffer.data;
  tinygltf::BufferView positions_view, normals_view, indices_view;
  positions_view.buffer = 0;
  positions_view.byteOffset = 0;
  positions_view.byteLength = position_bytes;
  positions_view.target = TINYGLTF_TARGET_ARRAY_BUFFER;
  normals_view.buffer = 0;
  normals_view.byteOffset = position_bytes;
  normals_view.byteLength = normal_bytes;
  normals_view.target = TINYGLTF_TARGET_ARRAY_BUFFER;
  indices_view.buffer = 0;
  indices_view.byteOffset = position_bytes + normal_bytes;
  indices_view.byteLength = data.size() - position_bytes - normal_bytes;
  indices_view.target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
  model.bufferViews = {positions_view, indices_view, normals_view};
}

// Accessors 0, 1, 2 over the views of the same numbers.
void add_accessors(tinygltf::Model& model, const TriMesh& mesh, const PackedMesh& pm) {
  const float *lo = pm.lo, *hi = pm.hi;
  tinygltf::Accessor positions, indices;
  positions.bufferView = 0;
  positions.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  positions.count = mesh.vertices.size();
  positions.type = TINYGLTF_TYPE_VEC3;
  positions.minValues = {lo[0], lo[1], lo[2]};
  positions.maxValues = {hi[0], hi[1], hi[2]};
  indices.bufferView = 1;
  indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  indices.count = mesh.faces.size() * 3;
  indices.type = TINYGLTF_TYPE_SCALAR;
  tinygltf::Accessor normals;
  normals.bufferView = 2;
  normals.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  normals.count = mesh.vertices.size();
  normals.type = TINYGLTF_TYPE_VEC3;
  model.accessors = {positions, indices, normals};
}

void add_matte_material(tinygltf::Model& model) {
  tinygltf::Material material;
  material.name = "smoothsketch";
  material.pbrMetallicRoughness.baseColorFactor = {0.79, 0.84, 0.93, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.6;
  model.materials.push_back(material);
}

// One triangle mesh in one node of the default scene.
void add_scene(tinygltf::Model& model) {
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = 0;
  primitive.attributes["NORMAL"] = 2;
  primitive.indices = 1;
  primitive.material = 0;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = "smoothsketch";
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.asset.version = "2.0";
  model.asset.generator = "smoothsketch";
}
}  // namespace

std::string encode_glb(const TriMesh& mesh) {
  tinygltf::Model model;
  const PackedMesh pm = pack_mesh(mesh);
  model.buffers.push_back(pm.buffer);
  add_buffer_views(model, pm);
  add_accessors(model, mesh, pm);
  add_matte_material(model);
  add_scene(model);

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw IoError("could not encode GLB");
  return out.str();
}

}  // namespace smoothsketch
