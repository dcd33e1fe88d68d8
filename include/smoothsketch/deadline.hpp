// SPDX-License-Identifier: GPL-3.0-or-later
// Cooperative cancellation: long loops poll a Deadline and stop with a LimitError.
// Header-only so any stage can take one in its options without a new link dependency.
#pragma once
#include <chrono>
#include <functional>
#include <string>

#include "smoothsketch/error.hpp"

namespace smoothsketch {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  Deadline() = default;  // never expires, never cancelled
  Deadline(double seconds, std::function<bool()> cancelled = {})
      : limit_seconds_(seconds),
        at_(Clock::now() + to_duration(seconds)),
        cancelled_(std::move(cancelled)) {}

  bool expired() const { return Clock::now() >= at_ || (cancelled_ && cancelled_()); }
  // Throws LimitError naming `where` once the deadline passed or the caller cancelled.
  void check(const std::string& where) const {
    if (expired())
      throw LimitError("the drawing took longer than the time limit of " + seconds_text() +
                           " s (in " + where + ")",
                       -1, -1, "raise PipelineOptions::time_limit_seconds or simplify the drawing");
  }
  // Cheap polling for tight loops: only looks at the clock every `every` calls.
  void poll(const std::string& where, unsigned every = 1024) const {
    if (++counter_ % every == 0) check(where);
  }
  // Same, without building a string on every call.
  void poll(const char* where, unsigned every = 1024) const {
    if (++counter_ % every == 0) check(where);
  }
  double limit_seconds() const { return limit_seconds_; }

 private:
  static Clock::duration to_duration(double s) {
    // Clamp so an absurd limit cannot overflow the clock.
    if (!(s < 1e9)) s = 1e9;
    if (!(s > 0)) s = 0;
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }
  std::string seconds_text() const {
    std::string t = std::to_string(limit_seconds_);
    while (t.size() > 1 && t.back() == '0') t.pop_back();
    if (!t.empty() && t.back() == '.') t.pop_back();
    return t;
  }
  double limit_seconds_ = 0;
  Clock::time_point at_ = Clock::time_point::max();
  std::function<bool()> cancelled_;
  mutable unsigned counter_ = 0;
};

}  // namespace smoothsketch
