// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: smoothsketch::fuzz::pipeline (see fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smoothsketch::fuzz::pipeline(data, size);
  return 0;
}
