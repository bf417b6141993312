# libFuzzer harnesses (VES_FUZZ=ON with clang; docs/fuzzing.md). One program per parser of
# outside input; each links only the libraries it needs. Seed corpora: corpus/<harness>/.
# scripts/fuzz builds and runs them.

function(ves_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  ves_target_warnings(${name})
endfunction()

ves_add_fuzzer(options_fuzz LIBS ves_io)
ves_add_fuzzer(event_script_fuzz LIBS ves_io)
ves_add_fuzzer(omni_hro_fuzz LIBS ves_environment)
ves_add_fuzzer(omni_csv_fuzz LIBS ves_environment)
ves_add_fuzzer(state_file_fuzz LIBS ves_lua)
ves_add_fuzzer(lua_api_fuzz LIBS ves_lua)
# dds_convert.cpp alone (not all of ves_dds: no participant code is needed to convert a sample).
ves_add_fuzzer(dds_convert_fuzz SOURCES ${PROJECT_SOURCE_DIR}/idl/dds_convert.cpp
               LIBS ves_messages ves_idl ves_io)
target_include_directories(dds_convert_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/idl)
