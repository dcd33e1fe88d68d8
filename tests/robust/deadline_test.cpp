// SPDX-License-Identifier: GPL-3.0-or-later
// The program's time limit is enforced from inside each stage: a Deadline that has passed (or a
// `cancelled` that says so) stops the stage that is running with a LimitError naming it.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "panels/drawings.hpp"
#include "smoothsketch/completion.hpp"
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/labeling.hpp"
#include "smoothsketch/panels.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;

namespace {

std::string data(const std::string& rel) { return std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Deadline cancelled_now() {
  return Deadline(1e9, [] { return true; });
}

// A limit of a microsecond that has certainly passed by the time the stage looks.
Deadline tiny_limit() {
  Deadline d(1e-6);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return d;
}

// Runs f, which must throw a LimitError; returns its message.
template <class F>
std::string limit_message(F&& f) {
  try {
    f();
  } catch (const LimitError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a LimitError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected a LimitError, nothing was thrown";
  return {};
}

// A sketch with endpoints (cusps and T-junctions): the bean.
PreparedSketch bean() { return prepare_sketch(read_sketch_file(data("sketches/bean.json"))); }

}  // namespace

TEST(Deadline, NeverExpiresByDefaultAndNamesThePlaceWhenItDoes) {
  const Deadline never;
  EXPECT_FALSE(never.expired());
  EXPECT_NO_THROW(never.check("anywhere"));
  const std::string m = limit_message([] { Deadline(0.5, [] { return true; }).check("the test"); });
  EXPECT_NE(m.find("time limit of 0.5 s (in the test)"), std::string::npos) << m;
  // poll() looks only every `every` calls.
  const Deadline gone = cancelled_now();
  EXPECT_NO_THROW(gone.poll("loop", 3));
  EXPECT_NO_THROW(gone.poll("loop", 3));
  EXPECT_THROW(gone.poll("loop", 3), LimitError);
}

TEST(Deadline, CompletionStopsInsideItsSearch) {
  const PreparedSketch s = bean();
  ASSERT_TRUE(s.has_endpoints());
  CompletionOptions o;
  EXPECT_FALSE(complete_drawing(s, o).alternatives.empty());  // the same input completes
  o.deadline = tiny_limit();
  std::string m = limit_message([&] { complete_drawing(s, o); });
  EXPECT_NE(m.find("(in completion: "), std::string::npos) << m;
  // A cancellation that arrives after some configurations were scored stops the search itself
  // (and is not taken for a failed configuration).
  int calls = 0;
  o.deadline = Deadline(1e9, [&calls] { return ++calls > 4; });
  m = limit_message([&] { complete_drawing(s, o); });
  EXPECT_NE(m.find("(in completion: "), std::string::npos) << m;
  EXPECT_GT(calls, 4);
}

TEST(Deadline, LabelingStops) {
  const LabeledDrawing d = testdata::load_completed("torus_oblique");
  LabelingOptions o;
  EXPECT_TRUE(label_drawing(d, o).consistent);
  o.deadline = cancelled_now();
  const std::string m = limit_message([&] { label_drawing(d, o); });
  EXPECT_NE(m.find("(in labeling: "), std::string::npos) << m;
}

TEST(Deadline, PanelsStop) {
  PanelOptions o;
  o.deadline = cancelled_now();
  const std::string m = limit_message([&] { build_panels(testdata::load_completed("bean"), o); });
  EXPECT_NE(m.find("(in panels: "), std::string::npos) << m;
}

TEST(Deadline, EmbeddingStopsInsideItsSolves) {
  const PanelComplex pc = build_panels(testdata::load_completed("torus_sphere"));
  EmbeddingOptions o;
  o.max_triangle_edge = 0.1;
  o.deadline = tiny_limit();
  std::string m = limit_message([&] { embed(pc, o); });
  EXPECT_NE(m.find("(in embedding: mass-spring relaxation)"), std::string::npos) << m;
  // Cancelled at the last look of a full run: while stitching the panels, after the solves.
  int calls = 0;
  o.deadline = Deadline(1e9, [&calls] { return ++calls < 0; });
  embed(pc, o);
  const int total = calls;
  ASSERT_GT(total, 3);
  calls = 0;
  o.deadline = Deadline(1e9, [&calls, total] { return ++calls >= total; });
  m = limit_message([&] { embed(pc, o); });
  EXPECT_NE(m.find("(in embedding: stitching the panels)"), std::string::npos) << m;
}

TEST(Deadline, ReadersAndPreparationStop) {
  // 5000 points: the JSON reader polls once per point and looks at the clock every 1024.
  std::string json =
      R"({"format":"smoothsketch-strokes","version":1,"strokes":[{"closed":true,"points":[)";
  for (int i = 0; i < 5000; ++i) {
    if (i) json += ',';
    json.append("[")
        .append(std::to_string(i % 71))
        .append(",")
        .append(std::to_string(i / 71))
        .append("]");
  }
  json += "]}]}";
  std::string m = limit_message([&] { read_sketch_json(json, cancelled_now()); });
  EXPECT_NE(m.find("(in reading the JSON"), std::string::npos) << m;
  const std::string svg = slurp(data("bad/svg_crossing_paths.svg"));
  m = limit_message([&] { read_sketch_svg(svg, cancelled_now()); });
  EXPECT_NE(m.find("(in reading the SVG"), std::string::npos) << m;
  m = limit_message([&] { read_sketch_file(data("sketches/bean.json"), cancelled_now()); });
  EXPECT_NE(m.find("(in reading the sketch file"), std::string::npos) << m;
  PrepareOptions po;
  po.deadline = cancelled_now();
  m = limit_message([&] { prepare_sketch(read_sketch_file(data("sketches/bean.json")), po); });
  EXPECT_NE(m.find("(in preparing the drawing: "), std::string::npos) << m;
}

// Through the pipeline: cancelled once a given stage has started, the run stops inside it.
TEST(Deadline, PipelineStopsInsideTheRunningStage) {
  const Sketch sketch = read_sketch_file(data("sketches/bean.json"));
  for (const auto& [stage, where] :
       {std::pair{"prepare", "(in preparing the drawing: "},
        std::pair{"complete", "(in completion: "}, std::pair{"panels", "(in panels: "},
        std::pair{"embedding", "(in embedding: "}}) {
    bool started = false;
    PipelineOptions o;
    o.time_limit_seconds = 300;
    o.progress = [&started, stage = std::string(stage)](const std::string& s) {
      started = started || s == stage;
    };
    o.cancelled = [&started] { return started; };
    const std::string m = limit_message([&] { run_pipeline(sketch, o); });
    EXPECT_NE(m.find(where), std::string::npos) << stage << ": " << m;
  }
  // A limit that passed before the run began stops it before the first stage.
  PipelineOptions o;
  o.time_limit_seconds = 1e-9;
  const std::string m = limit_message([&] { run_pipeline(sketch, o); });
  EXPECT_NE(m.find("time limit of"), std::string::npos) << m;
}
