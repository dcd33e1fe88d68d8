// SPDX-License-Identifier: GPL-3.0-or-later
// The report of one pipeline run, the same for `smoothsketch mesh --report` and the web API:
// counts and topology of the mesh, of the drawing and of the panel complex, per-stage times,
// what the surface stage did, the options that shape the mesh and the completion used. The apps
// add their own fit figures (key "fit").
#pragma once
#include <nlohmann/json.hpp>

#include "smoothsketch/pipeline.hpp"

namespace smoothsketch {

nlohmann::json run_report_json(const PipelineResult& result, const PipelineOptions& options);

}  // namespace smoothsketch
