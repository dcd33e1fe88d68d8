// SPDX-License-Identifier: GPL-3.0-or-later
// `smoothsketch complete IN -o OUT.svg [--json OUT.json] [--alternative K]`: the completed,
// labeled drawing as a picture (and as smoothsketch-completed JSON).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/pipeline_flags.hpp"
#include "cli/run_guarded.hpp"
#include "smoothsketch/completion.hpp"
#include "smoothsketch/completion_report.hpp"
#include "smoothsketch/mesh_io.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch::cli {

namespace {
struct CompleteArgs {
  std::string input, svg, json;
  PipelineFlags pipeline;
};

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string b = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = b.find_last_of('.');
  return dot == std::string::npos ? b : b.substr(0, dot);
}
}  // namespace

void add_complete_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<CompleteArgs>();
  CLI::App* cmd =
      app.add_subcommand("complete", "Infer hidden contours and Huffman labels; draw them as SVG");
  cmd->add_option("sketch", args->input, "Input drawing (.json or .svg)")->required();
  cmd->add_option("-o,--output", args->svg, "Output SVG picture")->required();
  cmd->add_option("--json", args->json,
                  "Also write the completed drawing (smoothsketch-completed JSON)");
  args->pipeline.add(cmd, {"alternative", "orient"});
  cmd->callback([args, &action] {
    action = [args] {
      return run_guarded([&] {
        PipelineOptions opt;
        args->pipeline.apply(opt);
        const int k = opt.alternative;
        PreparedSketch prepared = prepare_sketch(read_sketch_file(args->input), opt.prepare);
        const Completion c = complete_choosing_directions(prepared, {}, k);
        write_file_atomically(args->svg, completion_svg(prepared, c, k));
        if (!args->json.empty())
          write_file_atomically(args->json,
                                completion_json(prepared, c, k, base_name(args->input)));
        const auto& a = c.alternatives[k];
        std::cout << "completion " << k << " of " << c.alternatives.size() << ": energy "
                  << a.energy << ", score " << a.score << ", genus " << a.genus << ", components "
                  << a.components << "\n";
        return int(kOk);
      });
    };
  });
}

}  // namespace smoothsketch::cli
