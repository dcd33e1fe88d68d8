// SPDX-License-Identifier: GPL-3.0-or-later
// The package's watchdog, as the CLI's (apps/cli/watchdog.hpp): the work runs on a thread of
// its own while the caller waits with the GIL released; at the time limit the call raises
// LimitError, on a signal (Ctrl-C) the signal's exception, whether or not a stage has polled
// its deadline. A Python call cannot end the process, so a run given up on is cancelled and
// ends on its thread at its next poll; it owns everything it uses.
#pragma once
#include <nanobind/nanobind.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <thread>

#include "smoothsketch/deadline.hpp"

namespace smoothsketch::python {

template <class T>
T watched(double seconds, const std::shared_ptr<std::atomic<bool>>& cancel,
          std::function<T()> work) {
  auto task = std::make_shared<std::packaged_task<T()>>(std::move(work));
  std::future<T> result = task->get_future();
  std::thread worker([task] { (*task)(); });
  const Deadline limit(seconds);
  for (;;) {
    bool done;
    {
      nanobind::gil_scoped_release unlocked;
      done = result.wait_for(std::chrono::milliseconds(20)) == std::future_status::ready;
      // Joined, not left to end alone: the next call's thread then takes over its allocator
      // arena instead of growing a new one (about 2 ms of page faults on the bean).
      if (done) worker.join();
    }
    if (done) return result.get();
    const bool interrupted = PyErr_CheckSignals() != 0;
    if (interrupted || limit.expired()) {
      *cancel = true;
      worker.detach();
      if (interrupted) throw nanobind::python_error();
      limit.check("the package's watchdog");
    }
  }
}

}  // namespace smoothsketch::python
