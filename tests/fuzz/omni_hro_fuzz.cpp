// libFuzzer harness: the OMNI HRO 1-minute ASCII reader (omni_fuzz.hpp).
#include "omni_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ves::fuzz::fuzz_omni_file(".asc", data, size);
  return 0;
}
