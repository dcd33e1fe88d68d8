// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: smoothsketch::fuzz::json_reader (see fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smoothsketch::fuzz::json_reader(data, size);
  return 0;
}
