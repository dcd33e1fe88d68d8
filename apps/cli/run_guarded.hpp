// SPDX-License-Identifier: GPL-3.0-or-later
// Turns library errors into one message on stderr and the documented exit code.
#pragma once
#include <iostream>

#include "cli/commands.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch::cli {

template <class F>
int run_guarded(F&& body) {
  try {
    return body();
  } catch (const NotCompletableError& e) {
    std::cerr << "smoothsketch: cannot complete the drawing: " << e.what() << "\n";
    return kNotCompletable;
  } catch (const LimitError& e) {
    std::cerr << "smoothsketch: limit reached: " << e.what() << "\n";
    return kLimit;
  } catch (const IoError& e) {
    std::cerr << "smoothsketch: " << e.what() << "\n";
    return kIo;
  } catch (const Error& e) {
    std::cerr << "smoothsketch: invalid input: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "smoothsketch: out of memory (the drawing is too large)\n";
    return kLimit;
  }
}

}  // namespace smoothsketch::cli
