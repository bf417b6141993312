# VES_FUZZ: every target of the tree is built with the coverage instrumentation of libFuzzer and
# AddressSanitizer + UndefinedBehaviorSanitizer; the harnesses (tests/fuzz) link libFuzzer's
# main. clang only: GCC has no -fsanitize=fuzzer (Debian 12: packages clang, libclang-rt-14-dev).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "vesvision: VES_FUZZ needs clang (configure a separate build folder with "
                      "CC=clang CXX=clang++, or run scripts/fuzz); found ${CMAKE_CXX_COMPILER_ID}.")
endif()
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles(
  "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
  VES_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
ves_require(VES_HAVE_LIBFUZZER "libFuzzer (clang -fsanitize=fuzzer)" "libclang-rt-14-dev")

# UBSan findings abort (a fuzzer only sees a crash); -g for readable reports.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=address,undefined)
