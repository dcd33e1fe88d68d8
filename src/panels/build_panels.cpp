// SPDX-License-Identifier: GPL-3.0-or-later
// build_panels: exact arrangement -> labeling rules -> paneling -> extra vertices -> paneling
// again (paper section 5).
#include <cmath>

#include "labeling_rules.hpp"
#include "paneling.hpp"
#include "smoothsketch/arrangement.hpp"
#include "smoothsketch/panels.hpp"

namespace smoothsketch {

namespace {
// Index of the polyline point nearest to half the arc length, inserting the midpoint of the
// single segment when the edge has no interior point.
int middle_point(PlanarEdge& e) {
  if (e.polyline.size() == 2) {
    e.polyline.insert(e.polyline.begin() + 1, 0.5 * (e.polyline[0] + e.polyline[1]));
    return 1;
  }
  double total = 0;
  for (size_t i = 0; i + 1 < e.polyline.size(); ++i)
    total += norm(e.polyline[i + 1] - e.polyline[i]);
  double at = 0, best = INFINITY;
  int k = 1;
  for (size_t i = 1; i + 1 < e.polyline.size(); ++i) {
    at += norm(e.polyline[i] - e.polyline[i - 1]);
    if (std::abs(at - total / 2) < best) {
      best = std::abs(at - total / 2);
      k = static_cast<int>(i);
    }
  }
  return k;
}
}  // namespace

PanelComplex build_panels(const LabeledDrawing& drawing, const PanelOptions& options) {
  // The steps are each near-linear (the arrangement is CGAL's); the deadline is checked between
  // them.
  const Deadline& deadline = options.deadline;
  PlanarArrangement g = arrange_exactly(drawing);
  panels::check_labeling_rules(g);
  deadline.check("panels: planar arrangement");
  PanelComplex pc;
  panels::derive_paneling(g, pc);
  int extra = 0;
  for (int round = 0; round < 4; ++round) {
    deadline.check("panels: paneling");
    const std::vector<int> split = panels::edges_needing_extra_vertex(pc);
    if (split.empty()) break;
    for (int e : split) split_edge(g, e, middle_point(g.edges[e]), PlanarVertex::Kind::Extra);
    extra += static_cast<int>(split.size());
    panels::derive_paneling(g, pc);
  }
  pc.extra_vertices = extra;
  return pc;
}

}  // namespace smoothsketch
