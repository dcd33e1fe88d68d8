// SPDX-License-Identifier: GPL-3.0-or-later
// The drawing's polylines thinned for meshing. A pen gives a point every pixel or two: as
// constraints of the planar mesh those force tiny triangles all along the contours, which the
// surface stage would then spend most of its remeshing collapsing again.
#pragma once
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::embedding {

// Each polyline with points dropped where the chord over them stays within `tolerance` of
// every point it skips and is no longer than `max_chord`, nor than the local width there (the
// distance to the other polylines or to far parts of the same one: thin regions and the
// surroundings of the points where contours meet stay denser),
// down to max_chord / 4 (a light first pass). Kept points are drawing points; the ends are kept.
// A tolerance of 0 (or more than 200k points left after the light pass) returns the polylines
// as they are.
std::vector<std::vector<Vec2>> thinned_contours(const std::vector<std::vector<Vec2>>& lines,
                                                double max_chord, double tolerance);

}  // namespace smoothsketch::embedding
