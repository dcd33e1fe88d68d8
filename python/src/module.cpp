// SPDX-License-Identifier: GPL-3.0-or-later
// smoothsketch._core: the library's entry points for the Python package. The package's Python
// layer (python/smoothsketch) turns what users pass into the plain arguments taken here.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "errors.hpp"
#include "options.hpp"
#include "smoothsketch/completion.hpp"
#include "smoothsketch/mesh_io.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/run_report.hpp"
#include "smoothsketch/sketch.hpp"
#include "watched.hpp"

namespace smoothsketch::python {

namespace {

using StrokesIn = std::vector<std::pair<PointsIn, bool>>;

Sketch to_sketch(const StrokesIn& strokes) {
  Sketch sketch;
  sketch.strokes.reserve(strokes.size());
  for (const auto& [points, closed] : strokes)
    sketch.strokes.push_back({to_points(points), closed});
  return sketch;
}

nb::list strokes_out(Sketch&& sketch) {
  nb::list out;
  for (Stroke& s : sketch.strokes)
    out.append(nb::make_tuple(to_numpy<double, 2>(std::move(s.points)), s.closed));
  return out;
}

// Input strokes the pipeline reversed, and the groups it joined (each in order along it).
nb::dict stroke_changes_out(const PreparedSketch& prepared) {
  const StrokeChanges changes = stroke_changes(prepared);
  nb::dict d;
  d["reversed_strokes"] = changes.reversed;
  d["joined_strokes"] = changes.joined;
  return d;
}

// One meshing run. The arrays view its mesh; the report is made when asked for (it costs
// about as much as a tenth of the bean's pipeline, mostly the mesh's topology).
struct Run {
  PipelineResult result;
  PipelineOptions options;  // the report states them
};

Run mesh(const StrokesIn& strokes, const OptionNumbers& numbers, const OptionChoices& choices) {
  auto sketch = std::make_shared<const Sketch>(to_sketch(strokes));
  PipelineOptions opt = pipeline_options(numbers, choices);
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  opt.cancelled = [cancel] { return cancel->load(); };
  return watched<Run>(opt.time_limit_seconds, cancel, [sketch, opt] {
    Run run{run_pipeline(*sketch, opt), opt};
    // The report reads neither; they are the run's largest parts after the mesh.
    run.result.embedding = {};
    run.result.labeled = {};
    return run;
  });
}

std::string run_report(const Run& run) {
  nb::gil_scoped_release unlocked;
  return run_report_json(run.result, run.options).dump();
}

// Ranked alternatives, each a dict; curves in the drawing's own (screen) coordinates, as the
// strokes are given.
nb::tuple complete(const StrokesIn& strokes, const std::string& orient, double time_limit) {
  auto sketch = std::make_shared<const Sketch>(to_sketch(strokes));
  OptionChoices choices{{"orient", orient}};
  const PrepareOptions po = pipeline_options({{"time_limit", time_limit}}, choices).prepare;
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  using Completed = std::pair<PreparedSketch, Completion>;
  Completed done = watched<Completed>(time_limit, cancel, [sketch, po, time_limit, cancel] {
    const Deadline deadline(time_limit, [cancel] { return cancel->load(); });
    PrepareOptions p = po;
    p.deadline = deadline;
    CompletionOptions co;
    co.deadline = deadline;
    Completed out;
    out.first = prepare_sketch(*sketch, p);
    out.second = complete_choosing_directions(out.first, co);
    return out;
  });
  const PreparedSketch& prepared = done.first;
  const Frame& frame = prepared.frame;
  nb::list alternatives;
  for (const CompletionAlternative& a : done.second.alternatives) {
    nb::list curves;
    std::vector<Vec2> cusps;
    for (const HiddenPath& path : a.paths) {
      std::vector<Vec2> points;
      for (const Vec2& p : path.points) points.push_back(frame.to_screen(p));
      for (int c : path.hidden_cusps) cusps.push_back(points[c]);
      curves.append(to_numpy<double, 2>(std::move(points)));
    }
    nb::dict d;
    d["energy"] = a.energy;
    d["score"] = a.score;
    d["genus"] = a.genus;
    d["components"] = a.components;
    d["euler_characteristic"] = a.euler_characteristic;
    d["hidden_curves"] = curves;
    d["hidden_cusps"] = to_numpy<double, 2>(std::move(cusps));
    d["reversed_strokes"] = input_strokes(prepared, a.reversed_strokes);
    alternatives.append(d);
  }
  return nb::make_tuple(alternatives, strokes_out(drawing_as_used(prepared)),
                        stroke_changes_out(prepared));
}

nb::list read_sketch(const std::string& path) { return strokes_out(read_sketch_file(path)); }

void write_mesh_file(ArrayOut<double, 3> vertices, ArrayOut<int, 3> faces,
                     const std::string& path) {
  TriMesh mesh;
  mesh.vertices.resize(vertices.shape(0));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    mesh.vertices[i] = {vertices(i, 0), vertices(i, 1), vertices(i, 2)};
  mesh.faces.resize(faces.shape(0));
  for (std::size_t i = 0; i < mesh.faces.size(); ++i)
    mesh.faces[i] = {faces(i, 0), faces(i, 1), faces(i, 2)};
  if (!is_supported_mesh_extension(path))
    throw Error("unsupported output extension for '" + path + "'", -1, -1,
                "use .obj, .ply, .stl or .glb");
  nb::gil_scoped_release unlocked;
  write_mesh(mesh, path);
}

}  // namespace
}  // namespace smoothsketch::python

NB_MODULE(_core, m) {
  using namespace smoothsketch;
  using namespace smoothsketch::python;
  m.doc() = "The smoothsketch library's entry points (use the smoothsketch package instead).";
  register_error_translator();
  nb::class_<Run>(m, "Run")
      .def_prop_ro(
          "vertices", [](Run& run) { return view_of<double, 3>(run.result.mesh.vertices); },
          nb::rv_policy::reference_internal)
      .def_prop_ro(
          "faces", [](Run& run) { return view_of<int, 3>(run.result.mesh.faces); },
          nb::rv_policy::reference_internal)
      .def("stroke_changes", [](const Run& run) { return stroke_changes_out(run.result.prepared); })
      .def("report", &run_report);
  m.def("mesh", &mesh, nb::arg("strokes"), nb::arg("numbers"), nb::arg("choices"));
  m.def("complete", &complete, nb::arg("strokes"), nb::arg("orient"), nb::arg("time_limit"));
  m.def("read_sketch", &read_sketch, nb::arg("path"));
  m.def("write_mesh", &write_mesh_file, nb::arg("vertices"), nb::arg("faces"), nb::arg("path"));
  m.attr("__version__") = SMOOTHSKETCH_VERSION;
  // The options table: mesh()'s keyword arguments are made from it.
  m.attr("OPTIONS") = option_table();
}
