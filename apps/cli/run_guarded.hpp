// SPDX-License-Identifier: GPL-3.0-or-later
// Turns library errors into one message on stderr (options named by their flags) and the
// documented exit code.
#pragma once
#include <iostream>

#include "cli/commands.hpp"
#include "cli/pipeline_flags.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch::cli {

inline std::string said(const Error& e) { return in_cli_terms(e.what()); }

template <class F>
int run_guarded(F&& body) {
  try {
    return body();
  } catch (const NotCompletableError& e) {
    std::cerr << "smoothsketch: cannot complete the drawing: " << said(e) << "\n";
    return kNotCompletable;
  } catch (const LimitError& e) {
    std::cerr << "smoothsketch: limit reached: " << said(e) << "\n";
    return kLimit;
  } catch (const IoError& e) {
    std::cerr << "smoothsketch: " << said(e) << "\n";
    return kIo;
  } catch (const Error& e) {
    std::cerr << "smoothsketch: invalid input: " << said(e) << "\n";
    return kBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "smoothsketch: out of memory (the drawing is too large)\n";
    return kLimit;
  }
}

}  // namespace smoothsketch::cli
