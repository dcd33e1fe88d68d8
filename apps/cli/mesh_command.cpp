// SPDX-License-Identifier: GPL-3.0-or-later
// `smoothsketch mesh SKETCH -o OUT`: the main job.
#include <atomic>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/pipeline_flags.hpp"
#include "cli/run_guarded.hpp"
#include "cli/watchdog.hpp"
#include "smoothsketch/eval.hpp"
#include "smoothsketch/labeled_drawing.hpp"
#include "smoothsketch/mesh_io.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/run_report.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch::cli {

namespace {
struct MeshArgs {
  std::string input, output, report;
  PipelineFlags pipeline;
  double max_input_mb = 256;
};

// Refuses a file too big to read in memory before reading it (README "Limits").
void check_input_size(const std::string& path, double max_mb) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && double(bytes) > max_mb * 1024 * 1024)
    throw LimitError("'" + path + "' is " + std::to_string(bytes / (1024 * 1024)) +
                         " MiB, more than the limit of " + seconds_text(max_mb) + " MiB",
                     -1, -1, "raise --max-input-mb");
}
}  // namespace

void add_mesh_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<MeshArgs>();
  CLI::App* cmd = app.add_subcommand("mesh",
                                     "Turn a drawing (.json or .svg, or a completed drawing .json) "
                                     "into a closed mesh (.obj .ply .stl .glb)");
  cmd->add_option("sketch", args->input, "Input drawing")->required();
  cmd->add_option("-o,--output", args->output, "Output mesh; format from the extension")
      ->required();
  cmd->add_option("--report", args->report, "Write a JSON report (counts, topology, per-stage ms)");
  args->pipeline.add(
      cmd, {"stage", "alternative", "orient", "resolution", "inflation", "smoothing",
            "spring_steps", "remesher", "surface", "subdivisions", "anisotropic", "time_limit",
            "max_points", "max_strokes", "max_endpoints", "max_triangles"});
  cmd->add_option("--max-input-mb", args->max_input_mb, "Largest input file, MiB")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([&action, args] {
    action = [args] {
      return run_guarded([&] {
        if (!is_supported_mesh_extension(args->output))
          throw Error("unsupported output extension for '" + args->output + "'", -1, -1,
                      "use .obj, .ply, .stl or .glb");
        std::atomic<bool> cancel{false};
        PipelineOptions opt;
        args->pipeline.apply(opt);
        // Reading and meshing run under the watchdog; writing happens here, after it.
        const PipelineResult result = run_with_watchdog(opt.time_limit_seconds, cancel, [&] {
          check_input_size(args->input, args->max_input_mb);
          // One deadline from the start of reading; the pipeline polls it through `cancelled`
          // so reading and meshing together get the time limit.
          const Deadline whole_run(opt.time_limit_seconds, [&cancel] { return cancel.load(); });
          const std::string text = read_drawing_file_text(args->input, whole_run);
          opt.cancelled = [&whole_run] { return whole_run.expired(); };
          // A completed drawing (hidden contours given) skips preparation and completion.
          if (is_labeled_drawing_json(text))
            return run_pipeline_completed(read_labeled_drawing_json(text), opt);
          std::string ext = std::filesystem::path(args->input).extension().string();
          for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
          const bool svg = ext == ".svg";
          return run_pipeline(
              svg ? read_sketch_svg(text, whole_run) : read_sketch_json(text, whole_run), opt);
        });
        write_mesh(result.mesh, args->output);
        if (!args->report.empty()) {
          nlohmann::json j = run_report_json(result, opt);
          j["fit"] = run_fit_json(result.prepared, result.mesh);  // the mesh just written
          write_file_atomically(args->report, j.dump(2) + "\n");
        }
        return int(kOk);
      });
    };
  });
}

}  // namespace smoothsketch::cli
