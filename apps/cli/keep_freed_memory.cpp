// SPDX-License-Identifier: GPL-3.0-or-later
// Allocator settings for the one-shot commands (see commands.hpp).
#include <malloc.h>

#include "cli/commands.hpp"

namespace smoothsketch::cli {

void keep_freed_memory() {
#ifdef M_MMAP_THRESHOLD
  // Large blocks from the heap rather than fresh mappings, and the heap never trimmed: the
  // stages allocate and free big arrays one after another, and with glibc's defaults every
  // one of them comes back as zeroed pages at a page fault each (bean.json: 3.5k faults,
  // ~11 ms of a ~120 ms run). A command that runs once and exits loses nothing by keeping them.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
#endif
}

}  // namespace smoothsketch::cli
