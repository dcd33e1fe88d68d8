// SPDX-License-Identifier: GPL-3.0-or-later
// The run report both apps write (`mesh --report`, the web API): its figures are the result's,
// and its "fit" is the fit report of the mesh against the drawing as used.
#include <gtest/gtest.h>

#include <string>

#include "smoothsketch/eval.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/run_report.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;

namespace {
PipelineOptions bean_options() {
  PipelineOptions options;
  options.time_limit_seconds = 300;  // sanitizer builds are slow
  options.surface.resolution = 0.5;
  return options;
}

PipelineResult bean() {
  return run_pipeline(read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/sketches/bean.json"),
                      bean_options());
}
}  // namespace

TEST(RunReport, FiguresAreTheResults) {
  const PipelineOptions options = bean_options();
  const PipelineResult r = bean();
  const nlohmann::json j = run_report_json(r, options);
  EXPECT_EQ(j.at("vertices").get<size_t>(), r.mesh.vertices.size());
  EXPECT_EQ(j.at("faces").get<size_t>(), r.mesh.faces.size());
  EXPECT_EQ(j.at("genus").get<int>(), 0);
  EXPECT_TRUE(j.at("closed").get<bool>());
  EXPECT_EQ(j.at("tjunctions").get<int>(), 1);  // the bean: one T-junction, one cusp
  EXPECT_EQ(j.at("cusps").get<int>(), 1);
  EXPECT_EQ(j.at("complex_euler_characteristic").get<int>(), 2);
  double total = 0;
  for (const auto& [stage, ms] : j.at("stage_ms").items()) total += ms.get<double>();
  EXPECT_DOUBLE_EQ(j.at("total_ms").get<double>(), total);
  EXPECT_EQ(j.at("surface").at("fell_back").get<bool>(), r.surface.fell_back);
  EXPECT_DOUBLE_EQ(j.at("options").at("resolution").get<double>(), 0.5);
  EXPECT_EQ(j.at("completion").at("genus").get<int>(), 0);
}

TEST(RunReport, FitIsTheFitReportOfTheDrawingAsUsed) {
  const PipelineResult r = bean();
  EvalOptions eo;
  eo.raster = 256;
  nlohmann::json fit = run_fit_json(r.prepared, r.mesh, eo);
  EXPECT_GT(fit.at("ms").get<double>(), 0);
  fit.erase("ms");
  const FitReport expected = evaluate_fit(drawing_as_used(r.prepared), r.mesh, eo);
  EXPECT_EQ(fit, fit_report_json(expected));
  EXPECT_GT(fit.at("silhouette").at("iou").get<double>(), 0.95);
  EXPECT_EQ(fit.at("self_intersections").at("intersecting_pairs").get<int>(), 0);
  EXPECT_EQ(fit.at("validity").at("genus").get<int>(), 0);
}

TEST(RunReport, FitOfAnEmptyMeshSaysWhyItIsMissing) {
  PipelineResult r = bean();
  r.mesh = {};
  const nlohmann::json fit = run_fit_json(r.prepared, r.mesh);
  ASSERT_TRUE(fit.contains("error"));
  EXPECT_FALSE(fit.contains("silhouette"));
}
