// SPDX-License-Identifier: GPL-3.0-or-later
// Enforces the program's own time limit: the work runs on a worker thread; if it is not done
// in time the process prints the limit message and exits with kLimit. Callers write their
// outputs only after this returns, so a timed-out run leaves no file behind.
#pragma once
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <iostream>
#include <string>
#include <thread>

#include "commands.hpp"  // same folder: also included from tests

namespace smoothsketch::cli {

inline std::string seconds_text(double s) {
  std::string t = std::to_string(s);
  while (t.size() > 1 && t.back() == '0') t.pop_back();
  if (!t.empty() && t.back() == '.') t.pop_back();
  return t;
}

// `cancel` is raised just before exiting so cooperative loops stop touching shared state.
template <class F>
auto run_with_watchdog(double seconds, std::atomic<bool>& cancel, F&& work) -> decltype(work()) {
  using T = decltype(work());
  std::packaged_task<T()> task(std::forward<F>(work));
  std::future<T> result = task.get_future();
  std::thread worker(std::move(task));
  if (result.wait_for(std::chrono::duration<double>(seconds)) != std::future_status::ready) {
    cancel = true;
    std::cerr << "smoothsketch: limit reached: the drawing took longer than the time limit of "
              << seconds_text(seconds) << " s (hint: raise --time-limit or simplify the drawing)\n";
    std::fflush(nullptr);
    std::_Exit(kLimit);  // the worker may be deep in a stage; no destructors, no output
  }
  worker.join();
  return result.get();  // rethrows the worker's exception for run_guarded
}

}  // namespace smoothsketch::cli
