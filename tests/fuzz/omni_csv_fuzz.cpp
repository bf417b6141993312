// libFuzzer harness: the OMNI CSV export reader (omni_fuzz.hpp).
#include "omni_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ves::fuzz::fuzz_omni_file(".csv", data, size);
  return 0;
}
