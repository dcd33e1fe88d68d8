// SPDX-License-Identifier: GPL-3.0-or-later
// smoothsketch._core: the library's entry points for the Python package. The package's Python
// layer (python/smoothsketch) turns what users pass into the plain arguments taken here.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <string>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "errors.hpp"
#include "smoothsketch/completion.hpp"
#include "smoothsketch/mesh_io.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/run_report.hpp"
#include "smoothsketch/sketch.hpp"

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

PrepareOptions::Orient orient_option(const std::string& name) {
  PrepareOptions::Orient orient;
  if (!orient_from_name(name, &orient))
    throw Error("unknown orient '" + name + "'", -1, -1, "use 'infer' or 'keep'");
  return orient;
}

struct MeshOptions {
  double resolution, inflation, smoothing;
  int subdivisions, alternative;
  std::string orient, surface;
  double time_limit;
  PipelineLimits limits;
};

PipelineOptions pipeline_options(const MeshOptions& m) {
  PipelineOptions opt;
  opt.prepare.orient = orient_option(m.orient);
  opt.alternative = m.alternative;
  opt.surface.resolution = m.resolution;
  opt.surface.inflation = m.inflation;
  opt.surface.smoothing = m.smoothing;
  opt.surface.subdivisions = m.subdivisions;
  if (m.surface != "smooth" && m.surface != "paper")
    throw Error("unknown surface '" + m.surface + "'", -1, -1, "use 'smooth' or 'paper'");
  opt.surface.method = m.surface == "paper" ? SurfaceMethod::Paper : SurfaceMethod::Smooth;
  opt.time_limit_seconds = m.time_limit;
  opt.limits = m.limits;
  opt.prepare.max_strokes = m.limits.max_strokes;  // one limit, checked where it applies
  opt.prepare.max_total_points = m.limits.max_points;
  return opt;
}

// One meshing run. The arrays view its mesh; the report is made when asked for (it costs
// about as much as a tenth of the bean's pipeline, mostly the mesh's topology).
struct Run {
  PipelineResult result;
  PipelineOptions options;  // the report states them
};

Run mesh(const StrokesIn& strokes, const MeshOptions& m) {
  const Sketch sketch = to_sketch(strokes);
  const PipelineOptions opt = pipeline_options(m);
  nb::gil_scoped_release unlocked;  // threads mesh drawings in parallel
  Run run{run_pipeline(sketch, opt), opt};
  // The report reads neither; they are the run's largest parts after the mesh.
  run.result.embedding = {};
  run.result.labeled = {};
  return run;
}

std::string run_report(const Run& run) {
  nb::gil_scoped_release unlocked;
  return run_report_json(run.result, run.options).dump();
}

// Ranked alternatives, each a dict; curves in the drawing's own (screen) coordinates.
nb::tuple complete(const StrokesIn& strokes, const std::string& orient, double time_limit) {
  const Sketch sketch = to_sketch(strokes);
  PrepareOptions po;
  po.orient = orient_option(orient);
  const Deadline deadline(time_limit);
  po.deadline = deadline;
  CompletionOptions co;
  co.deadline = deadline;
  PreparedSketch prepared;
  Completion completion;
  {
    nb::gil_scoped_release unlocked;
    prepared = prepare_sketch(sketch, po);
    completion = complete_choosing_directions(prepared, co);
  }
  const Frame& frame = prepared.frame;
  nb::list alternatives;
  for (const CompletionAlternative& a : completion.alternatives) {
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
    alternatives.append(d);
  }
  return nb::make_tuple(alternatives, strokes_out(drawing_as_used(prepared)));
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
  nb::class_<MeshOptions>(m, "MeshOptions")
      .def(
          "__init__",
          [](MeshOptions* self, double resolution, double inflation, double smoothing,
             int subdivisions, int alternative, std::string orient, std::string surface,
             double time_limit, std::size_t max_points, std::size_t max_strokes,
             std::size_t max_endpoints, std::size_t max_triangles) {
            new (self) MeshOptions{resolution,
                                   inflation,
                                   smoothing,
                                   subdivisions,
                                   alternative,
                                   std::move(orient),
                                   std::move(surface),
                                   time_limit,
                                   {max_points, max_strokes, max_endpoints, max_triangles}};
          },
          nb::kw_only(), nb::arg("resolution"), nb::arg("inflation"), nb::arg("smoothing"),
          nb::arg("subdivisions"), nb::arg("alternative"), nb::arg("orient"), nb::arg("surface"),
          nb::arg("time_limit"), nb::arg("max_points"), nb::arg("max_strokes"),
          nb::arg("max_endpoints"), nb::arg("max_triangles"));
  nb::class_<Run>(m, "Run")
      .def_prop_ro(
          "vertices", [](Run& run) { return view_of<double, 3>(run.result.mesh.vertices); },
          nb::rv_policy::reference_internal)
      .def_prop_ro(
          "faces", [](Run& run) { return view_of<int, 3>(run.result.mesh.faces); },
          nb::rv_policy::reference_internal)
      .def("report", &run_report);
  m.def("mesh", &mesh, nb::arg("strokes"), nb::arg("options"));
  m.def("complete", &complete, nb::arg("strokes"), nb::arg("orient"), nb::arg("time_limit"));
  m.def("read_sketch", &read_sketch, nb::arg("path"));
  m.def("write_mesh", &write_mesh_file, nb::arg("vertices"), nb::arg("faces"), nb::arg("path"));
  m.attr("__version__") = SMOOTHSKETCH_VERSION;
  // The library's defaults, which the package's keyword arguments repeat (tested).
  const PipelineOptions defaults;
  nb::dict d;
  d["resolution"] = defaults.surface.resolution;
  d["inflation"] = defaults.surface.inflation;
  d["smoothing"] = defaults.surface.smoothing;
  d["subdivisions"] = defaults.surface.subdivisions;
  d["alternative"] = defaults.alternative;
  d["time_limit"] = defaults.time_limit_seconds;
  d["max_points"] = defaults.limits.max_points;
  d["max_strokes"] = defaults.limits.max_strokes;
  d["max_endpoints"] = defaults.limits.max_endpoints;
  d["max_triangles"] = defaults.limits.max_triangles;
  m.attr("DEFAULTS") = d;
}
