// SPDX-License-Identifier: GPL-3.0-or-later
// The one wording of both arrangement builders' errors about a completed drawing that is not
// generic (docs/design.md 2): what is wrong, where in the drawing, and the same hint.
#pragma once
#include <string>

#include "smoothsketch/error.hpp"
#include "smoothsketch/geometry.hpp"

namespace smoothsketch::arrangement_detail {

inline Error not_generic(const std::string& what, const Frame& frame, Vec2 at, int curve = -1,
                         int point = -1) {
  return Error(what + " at " + frame.where(at), curve, point,
               "contours must be generic: two at a crossing, crossing transversally, no cusp on "
               "a crossing");
}

// The labeling's rule at every point that is neither a cusp nor a crossing.
inline constexpr const char* kVisibilityChange =
    "a contour changes visibility where it has neither a cusp nor a crossing";
// Both builders' check of the sheet counts (R0: n(left) = n(right) + 2, outside 0).
inline constexpr const char* kInconsistentSheetCounts =
    "the sheet counts of the regions are inconsistent: the curves are not generic, or their "
    "labels or orientation are inconsistent";

}  // namespace smoothsketch::arrangement_detail
