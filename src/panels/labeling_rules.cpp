// SPDX-License-Identifier: GPL-3.0-or-later
#include "labeling_rules.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "smoothsketch/error.hpp"

namespace smoothsketch::panels {

void check_labeling_rules(const PlanarArrangement& g) {
  for (size_t e = 0; e < g.edges.size(); ++e) {
    const PlanarEdge& pe = g.edges[e];
    const int nl = g.faces[pe.left_face].sheets, nr = g.faces[pe.right_face].sheets;
    if (nr < 0 || nl < 0)
      throw Error(
          "a region has a negative number of surface sheets: the labeling/orientation is "
          "inconsistent (R0)",
          pe.curve, -1, "outer contours must run counter-clockwise as seen, holes clockwise");
    // R1, R2
    if (pe.visible && pe.label != 0)
      throw Error("a visible contour edge has label " + std::to_string(pe.label) + " (R1)",
                  pe.curve);
    if (!pe.visible && pe.label < 1)
      throw Error("a hidden contour edge has label " + std::to_string(pe.label) + " (R1)",
                  pe.curve);
    if (pe.label < 0 || pe.label > nr)
      throw Error("label " + std::to_string(pe.label) + " exceeds the " + std::to_string(nr) +
                      " sheets on the contour's right side (R2)",
                  pe.curve, -1, "the labeling/orientation is inconsistent");
  }
  // R3 at cusps; R4, R5 at crossings.
  for (size_t v = 0; v < g.vertices.size(); ++v) {
    const auto oc = g.vertex_origin[v].first,
               op =
                   g.vertex_origin[v].second;  // no structured binding: clang 14 cannot capture one
    auto error_here = [&](const std::string& what) {
      const Vec2 p = g.vertices[v].position;
      return Error(what + " at " + g.frame.where(p), oc, op);
    };
    if (g.vertices[v].kind == PlanarVertex::Kind::Cusp) {
      const auto [in, out] = g.strands[v][0];
      if (std::abs(g.edges[out].label - g.edges[in].label) != 1)
        throw error_here("the label must change by exactly 1 at a cusp (R3)");
    } else if (g.vertices[v].kind == PlanarVertex::Kind::Crossing) {
      const auto s = g.strands[v];
      // Transversality: the other strand's two half-edges separate this strand's two.
      const auto& out = g.outgoing[v];
      auto pos = [&](int h) {
        return static_cast<int>(std::find(out.begin(), out.end(), h) - out.begin());
      };
      const int a_out = pos(2 * s[0].second), a_back = pos(2 * s[0].first + 1);
      const int b_out = pos(2 * s[1].second), b_back = pos(2 * s[1].first + 1);
      auto between = [&](int x) {  // strictly ccw-between a_out and a_back
        return (x - a_out + 4) % 4 < (a_back - a_out + 4) % 4;
      };
      if (between(b_out) == between(b_back))
        throw error_here("two contours touch without crossing");
      const int d0 = g.edges[s[0].second].label - g.edges[s[0].first].label;
      const int d1 = g.edges[s[1].second].label - g.edges[s[1].first].label;
      if (!((d0 == 0 && std::abs(d1) == 2) || (d1 == 0 && std::abs(d0) == 2))) {
        if (g.edges[s[0].first].visible && g.edges[s[1].first].visible &&
            g.edges[s[0].second].visible && g.edges[s[1].second].visible)
          throw error_here(
              "two visible contours cross (one of them must end in a T-junction there)");
        throw error_here("at a crossing exactly one contour must change its label, by 2 (R4)");
      }
      const int f = d0 == 0 ? 0 : 1;  // the occluder
      const auto& occ = s[f];
      const auto& und = s[1 - f];
      // u goes from the occluder's right to its left iff its outgoing half-edge is ccw-between
      // the occluder's outgoing and backward half-edges.
      const int o_out = pos(2 * occ.second), o_back = pos(2 * occ.first + 1),
                u_out = pos(2 * und.second);
      const bool right_to_left = (u_out - o_out + 4) % 4 < (o_back - o_out + 4) % 4;
      const int du = g.edges[und.second].label - g.edges[und.first].label;
      if (du != (right_to_left ? 2 : -2))
        throw error_here(
            "the occluded contour's label must rise by 2 passing from the occluder's right to its "
            "left and fall by 2 the other way (R4)");
      if (std::min(g.edges[und.first].label, g.edges[und.second].label) < g.edges[occ.first].label)
        throw error_here("the occluded contour is labelled in front of its occluder (R5)");
    }
  }
}

}  // namespace smoothsketch::panels
