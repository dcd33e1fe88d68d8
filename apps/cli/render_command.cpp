// SPDX-License-Identifier: GPL-3.0-or-later
// `smoothsketch render MESH -o OUT.png [--sketch S]`: front view with strokes, oblique view.
#include <memory>

#include "cli/commands.hpp"
#include "cli/run_guarded.hpp"
#include "smoothsketch/eval.hpp"
#include "smoothsketch/mesh_io.hpp"

namespace smoothsketch::cli {

void add_render_command(CLI::App& app, Action& action) {
  struct Args {
    std::string mesh, output, sketch;
    int size = 512;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Picture of a mesh: front view (strokes overlaid) and oblique view, shaded");
  cmd->add_option("mesh", a->mesh, "The mesh (.obj or .ply)")->required();
  cmd->add_option("-o,--output", a->output, "Output .png")->required();
  cmd->add_option("--sketch", a->sketch, "Overlay this drawing's strokes on the front view");
  cmd->add_option("--size", a->size, "Pixels per view (512)")->check(CLI::Range(64, 4096));
  cmd->callback([&action, a] {
    action = [a] {
      return run_guarded([&] {
        const TriMesh mesh = read_mesh(a->mesh);
        Sketch sketch;
        if (!a->sketch.empty()) sketch = load_sketch_for_eval(a->sketch);
        render_png(mesh, a->sketch.empty() ? nullptr : &sketch, a->output, a->size);
        return int(kOk);
      });
    };
  });
}

}  // namespace smoothsketch::cli
