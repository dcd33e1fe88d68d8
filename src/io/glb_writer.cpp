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

std::string encode_glb(const TriMesh& mesh) {
  tinygltf::Model model;
  tinygltf::Buffer buffer;
  std::vector<unsigned char>& data = buffer.data;
  auto append = [&data](const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    data.insert(data.end(), b, b + n);
  };
  float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const float c = checked_float(mesh.vertices[i][k], i, k, "GLB file");
      if (i == 0 || c < lo[k]) lo[k] = c;
      if (i == 0 || c > hi[k]) hi[k] = c;
      append(&c, sizeof c);
    }
  }
  const size_t position_bytes = data.size();
  for (const auto& n : vertex_normals(mesh)) append(n.data(), sizeof n);
  const size_t normal_bytes = data.size() - position_bytes;
  for (const Tri& f : mesh.faces)
    for (int i : f) {
      const uint32_t u = static_cast<uint32_t>(i);
      append(&u, sizeof u);
    }
  model.buffers.push_back(buffer);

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

  tinygltf::Material material;
  material.name = "smoothsketch";
  material.pbrMetallicRoughness.baseColorFactor = {0.79, 0.84, 0.93, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.6;
  model.materials.push_back(material);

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

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw IoError("could not encode GLB");
  return out.str();
}

}  // namespace smoothsketch
