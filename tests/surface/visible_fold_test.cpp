// SPDX-License-Identifier: GPL-3.0-or-later
// Along the drawn contour, away from cusps and T-junctions, the surface turns back smoothly:
// leg tips and a body's ends are round rims, not knife edges where the two sheets meet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/closed_surface.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"
#include "surface/face_angles.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {
namespace {

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const double ux = b.x - a.x, uy = b.y - a.y;
  const double l2 = ux * ux + uy * uy;
  const double s = l2 > 0 ? std::clamp(((p.x - a.x) * ux + (p.y - a.y) * uy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - s * ux, p.y - a.y - s * uy);
}

TEST(VisibleFolds, FourLeggedBodyIsRoundAlongItsDrawnContour) {
  const Sketch sketch =
      read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/real/four_legs.json");
  PipelineOptions o;
  o.time_limit_seconds = 300;
  const PipelineResult r = run_pipeline(sketch, o);
  ASSERT_TRUE(test_common::is_closed_surface(r.mesh, test_common::genus(0)));
  EXPECT_FALSE(r.surface.fell_back);
  EXPECT_EQ(r.surface.reverted_vertices, 0);

  // The strokes in the mesh's frame (x, -y); every stroke is open: its ends are the drawing's
  // cusps and T-junctions, where the surface is shaped by another cause.
  std::vector<std::vector<Vec2>> strokes;
  std::vector<Vec2> ends;
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (const Stroke& s : sketch.strokes) {
    auto& q = strokes.emplace_back();
    for (const Vec2& p : s.points) {
      q.push_back({p.x, -p.y});
      lo = {std::min(lo.x, p.x), std::min(lo.y, -p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, -p.y)};
    }
    ASSERT_FALSE(s.closed);
    ends.push_back(q.front());
    ends.push_back(q.back());
  }
  const double diag = std::hypot(hi.x - lo.x, hi.y - lo.y);
  auto on_contour = [&](const Vec3& v) {
    for (const auto& q : strokes)
      for (size_t i = 0; i + 1 < q.size(); ++i)
        if (distance_to_segment({v[0], v[1]}, q[i], q[i + 1]) < 2e-3 * diag) return true;
    return false;
  };
  std::vector<char> on(r.mesh.vertices.size());
  for (size_t v = 0; v < on.size(); ++v) on[v] = on_contour(r.mesh.vertices[v]);

  const surface::EdgeTable edges = surface::edge_table(r.mesh);
  int along = 0;
  double worst = 0;
  for (size_t e = 0; e < edges.edges.size(); ++e) {
    const auto [a, b] = edges.edges[e];
    if (!on[a] || !on[b]) continue;
    const Vec2 mid{0.5 * (r.mesh.vertices[a][0] + r.mesh.vertices[b][0]),
                   0.5 * (r.mesh.vertices[a][1] + r.mesh.vertices[b][1])};
    bool near_end = false;
    for (const Vec2& c : ends) near_end |= std::hypot(mid.x - c.x, mid.y - c.y) < 0.1 * diag;
    if (near_end) continue;
    ++along;
    worst = std::max(worst,
                     fixtures::face_angle(r.mesh, edges.edge_faces[e][0], edges.edge_faces[e][1]));
  }
  EXPECT_GT(along, 500);  // the outline of the body and of all four legs
  // Held in x, y while smoothing, the rims became knife edges here (47 degrees at a leg tip).
  EXPECT_LT(worst, 35) << along << " edges along the drawn contour";
}

}  // namespace
}  // namespace smoothsketch
