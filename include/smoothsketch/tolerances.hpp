// SPDX-License-Identifier: GPL-3.0-or-later
// Numeric guards shared by the stages, named once. A stage's own tolerances, tied to its
// geometry, are named where they are used.
#pragma once

namespace smoothsketch {

// The smallest denominator a division by a length, a squared length or an area may have: keeps
// the quotient finite where that measure is 0 without changing it anywhere else.
inline constexpr double kNonZero = 1e-300;

}  // namespace smoothsketch
