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
  std::string input, output, report, stage = "final", orient = "infer", remesher = "adaptive",
                                     surface = "smooth";
  int alternative = 0;
  double resolution = 1.0, inflation = 1.0, smoothing = 1.0, time_limit = 5.0;
  int anisotropic = 0;
  int spring_steps = SurfaceOptions{}.spring_steps;
  int subdivisions = SurfaceOptions{}.subdivisions;
  PipelineLimits limits;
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
  cmd->add_option("--stage", args->stage, "Stop after this stage: embedding | final")
      ->check(CLI::IsMember({"embedding", "final"}));
  cmd->add_option("--alternative", args->alternative, "Use the K-th ranked completion (0 = best)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--orient", args->orient, kOrientHelp)
      ->check(CLI::IsMember({"infer", "auto", "keep", "as-drawn"}));
  cmd->add_option("--resolution", args->resolution, "Mesh resolution, 1 = default, larger is finer")
      ->check(CLI::Range(0.1, 8.0));
  cmd->add_option("--inflation", args->inflation, "Inflation, 1 = round")
      ->check(CLI::Range(0.0, 4.0));
  cmd->add_option("--smoothing", args->smoothing, "Smoothing strength, 0 = none")
      ->check(CLI::Range(0.0, 4.0));
  cmd->add_option("--spring-steps", args->spring_steps,
                  "Mass-spring inflation steps after Taubin smoothing (paper section 6; 0 = off)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--remesher", args->remesher,
                  "adaptive (our graded remesher onto the analytic lift) | cgal (CGAL's isotropic "
                  "remeshing)")
      ->check(CLI::IsMember({"adaptive", "cgal"}))
      ->capture_default_str();
  cmd->add_option("--surface", args->surface,
                  "smooth (ours: embedded, smooth) | paper (the paper's chain from the topological "
                  "embedding: remesh, Taubin, constant-pressure mass springs; may self-intersect)")
      ->check(CLI::IsMember({"smooth", "paper"}))
      ->capture_default_str();
  cmd->add_option("--subdivisions", args->subdivisions,
                  "Loop subdivision levels after smoothing (each: 4x the faces; the steps before "
                  "work coarser)")
      ->check(CLI::Range(0, 3))
      ->capture_default_str();
  cmd->add_option("--anisotropic", args->anisotropic,
                  "Taubin 2001 anisotropic smoothing rounds after the rest (0 = off)")
      ->check(CLI::Range(0, 20));
  cmd->add_option("--time-limit", args->time_limit, "Seconds before giving up on one drawing")
      ->check(CLI::Range(0.1, 3600.0));
  cmd->add_option("--max-points", args->limits.max_points, "Most input points over all strokes")
      ->capture_default_str();
  cmd->add_option("--max-strokes", args->limits.max_strokes, "Most input strokes")
      ->capture_default_str();
  cmd->add_option("--max-endpoints", args->limits.max_endpoints, "Most open-stroke ends")
      ->capture_default_str();
  cmd->add_option("--max-triangles", args->limits.max_triangles, "Most triangles in the mesh")
      ->capture_default_str();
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
        // Reading and meshing run under the watchdog; writing happens here, after it.
        const PipelineResult result = run_with_watchdog(args->time_limit, cancel, [&] {
          check_input_size(args->input, args->max_input_mb);
          // One deadline from the start of reading; the pipeline polls it through `cancelled`
          // so reading and meshing together get the time limit.
          const Deadline whole_run(args->time_limit, [&cancel] { return cancel.load(); });
          const std::string text = read_drawing_file_text(args->input, whole_run);
          PipelineOptions opt;
          orient_from_name(args->orient, &opt.prepare.orient);
          opt.alternative = args->alternative;
          opt.stop_after = args->stage == "embedding" ? Stage::Embedding : Stage::Final;
          opt.surface.resolution = args->resolution;
          opt.surface.inflation = args->inflation;
          opt.surface.smoothing = args->smoothing;
          opt.surface.anisotropic_iterations = args->anisotropic;
          opt.surface.spring_steps = args->spring_steps;
          opt.surface.subdivisions = args->subdivisions;
          opt.surface.remesher = args->remesher == "adaptive" ? Remesher::Adaptive : Remesher::Cgal;
          opt.surface.method =
              args->surface == "paper" ? SurfaceMethod::Paper : SurfaceMethod::Smooth;
          opt.time_limit_seconds = args->time_limit;
          opt.limits = args->limits;
          opt.prepare.max_strokes =
              args->limits.max_strokes;  // one limit, checked where it applies
          opt.prepare.max_total_points = args->limits.max_points;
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
          nlohmann::json j = run_report_json(result);
          // The same fit figures `smoothsketch eval` prints, for the mesh just written.
          // Extreme coordinates (near 1e308) can defeat the rasterizer: the mesh still counts.
          try {
            // Against the drawing as used (joined, re-oriented), as the web app reports it.
            j["fit"] = nlohmann::json::parse(
                fit_report_json(evaluate_fit(drawing_as_used(result.prepared), result.mesh)));
          } catch (const std::exception& e) {
            j["fit"] = {{"error", e.what()}};
          }
          write_file_atomically(args->report, j.dump(2) + "\n");
        }
        return int(kOk);
      });
    };
  });
}

}  // namespace smoothsketch::cli
