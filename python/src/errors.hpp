// SPDX-License-Identifier: GPL-3.0-or-later
// Library errors raised as the Python package's exceptions (smoothsketch/_errors.py), with the
// stroke, point and hint as attributes and options named by their keyword arguments.
#pragma once

namespace smoothsketch::python {

void register_error_translator();

}  // namespace smoothsketch::python
