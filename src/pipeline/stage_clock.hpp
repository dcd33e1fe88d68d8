// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the two pipeline entries (from a sketch, from a completed drawing): the per-stage
// clock and the stages after completion.
#pragma once
#include <chrono>
#include <string>

#include "smoothsketch/pipeline.hpp"

namespace smoothsketch::pipeline_detail {

// Times one stage into the result and enforces the program's own time limit between stages.
class StageClock {
 public:
  StageClock(PipelineResult& r, const PipelineOptions& o)
      : result_(r), options_(o), deadline_(pipeline_deadline(o)) {}
  template <class F>
  void run(const std::string& name, F&& f) {
    deadline_.check("before stage " + name);
    if (options_.progress) options_.progress(name);
    const auto t0 = now();
    f();
    const auto t1 = now();
    result_.stage_ms[name] = std::chrono::duration<double, std::milli>(t1 - t0).count();
    deadline_.check("stage " + name);
  }
  const Deadline& deadline() const { return deadline_; }

 private:
  static std::chrono::steady_clock::time_point now() { return std::chrono::steady_clock::now(); }
  PipelineResult& result_;
  const PipelineOptions& options_;
  Deadline deadline_;
};

// Panels, embedding and surface from r.labeled (world frame), then the mesh into r.prepared's
// output frame.
void mesh_labeled_drawing(PipelineResult& r, StageClock& clock, const PipelineOptions& options);

}  // namespace smoothsketch::pipeline_detail
