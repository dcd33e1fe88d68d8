// SPDX-License-Identifier: GPL-3.0-or-later
// The rules a labeled drawing must satisfy before it is paneled (docs/design.md 4.2).
#pragma once
#include "smoothsketch/arrangement.hpp"

namespace smoothsketch::panels {

// Checks rules R0-R5 on the exact arrangement of a labeled drawing; throws smoothsketch::Error
// naming the curve and point of the first violation.
void check_labeling_rules(const PlanarArrangement& g);

}  // namespace smoothsketch::panels
