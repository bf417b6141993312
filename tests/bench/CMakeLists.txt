# Benchmarks (Google Benchmark). Run: build/tests/bench/ves_bench
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(srcs)
  add_executable(ves_bench ${srcs})
  target_link_libraries(ves_bench PRIVATE ves_physics ves_environment ves_io benchmark::benchmark benchmark::benchmark_main)
  ves_target_warnings(ves_bench)
endif()

# The string engine's scaling table (docs/performance.md): build/tests/bench/ves_string_scaling
add_executable(ves_string_scaling ${CMAKE_CURRENT_SOURCE_DIR}/string_scaling.cpp)
target_link_libraries(ves_string_scaling PRIVATE ves_physics)
ves_target_warnings(ves_string_scaling)
