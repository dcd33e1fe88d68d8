// libFuzzer harness: smoothsketch::fuzz::json_reader (see fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smoothsketch::fuzz::json_reader(data, size);
  return 0;
}
