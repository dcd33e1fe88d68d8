// SPDX-License-Identifier: GPL-3.0-or-later
// Library messages name the options that would help by their library names
// (`PipelineLimits::max_points`); each app says them in its own terms: the command line's flags,
// the web API's parameters, the Python package's keyword arguments.
#pragma once
#include <string>

namespace smoothsketch {

enum class OptionWording { CommandLine, WebApi, Python };

// `message` with every library option name it contains replaced by the app's name for it (a name
// the app has no setting for is left as it is).
std::string in_app_terms(std::string message, OptionWording wording);

}  // namespace smoothsketch
