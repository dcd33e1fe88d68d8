// SPDX-License-Identifier: GPL-3.0-or-later
// The README's library example: a drawing in, a closed mesh out.
#include <iostream>

#include "smoothsketch/mesh_io.hpp"
#include "smoothsketch/pipeline.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: consumer SKETCH.json OUT.obj\n";
    return 2;
  }
  try {
    const smoothsketch::Sketch sketch = smoothsketch::read_sketch_file(argv[1]);
    const smoothsketch::PipelineResult result = smoothsketch::run_pipeline(sketch);
    smoothsketch::write_mesh(result.mesh, argv[2]);
    std::cout << result.mesh.vertices.size() << " vertices, " << result.mesh.faces.size()
              << " faces\n";
  } catch (const smoothsketch::Error& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
