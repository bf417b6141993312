cmake_minimum_required(VERSION 3.22)
project(vesvision VERSION 0.1.0 LANGUAGES C CXX)

# vesvision: dynamic simulator of the electric solar wind sail (E-sail).
# Layout: sim_node/ (physics core, environment, io, app), flight_node/, idl/, viewer_node/,
# lua/, tests/, docs/ -- see docs/architecture.md.

option(VES_BUILD_TESTS "Build the test suite (GoogleTest)" ON)
option(VES_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(VES_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(VES_SANITIZE_CORE_ONLY "With VES_SANITIZE: build only the physics core and its tests" OFF)
# libFuzzer harnesses of every parser of outside input (tests/fuzz, docs/fuzzing.md): needs
# CC=clang CXX=clang++, builds only the libraries the harnesses link, under ASan+UBSan.
option(VES_FUZZ "Build only the libFuzzer harnesses (clang; docs/fuzzing.md)" OFF)
# flight_node alone (C99 + Fast DDS, no physics) for flight-like hardware: only idl/ and
# flight_node/, only their dependencies looked for (docs/flight_api.md).
option(VES_FLIGHT_ONLY "Build only flight_node: no physics, Lua, netCDF or GL needed" OFF)
if(VES_FUZZ AND (VES_FLIGHT_ONLY OR VES_SANITIZE OR VES_SANITIZE_CORE_ONLY))
  message(FATAL_ERROR "vesvision: VES_FUZZ builds its own sanitized tree; set VES_FLIGHT_ONLY, "
                      "VES_SANITIZE and VES_SANITIZE_CORE_ONLY to OFF.")
endif()
if(VES_FUZZ)
  # The harnesses are their own programs; no GoogleTest or Google Benchmark in this tree.
  set(VES_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(VES_BENCHMARKS OFF CACHE BOOL "" FORCE)
endif()
if(VES_FLIGHT_ONLY AND VES_SANITIZE_CORE_ONLY)
  message(FATAL_ERROR "vesvision: VES_FLIGHT_ONLY and VES_SANITIZE_CORE_ONLY exclude each other "
                      "(the one builds no physics, the other only the physics); set one to OFF.")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VesDependencies)
include(VesHelpers)

if(VES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Bitwise reproducibility: no value-changing floating-point contraction across builds.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)

enable_testing()
if(VES_FUZZ)
  include(VesFuzz)  # clang check and the sanitizer flags of every target below
  add_subdirectory(sim_node)  # ves_io, ves_environment, ves_bodies
  add_subdirectory(lua)       # ves_lua
  add_subdirectory(idl)       # ves_idl (generated types) and dds_convert.cpp
  add_subdirectory(tests/fuzz)
elseif(VES_FLIGHT_ONLY)
  # The DDS type support + ves_dds, the flight API, the example algorithms, flight_node.
  add_subdirectory(idl)
  add_subdirectory(flight_node)
  if(VES_BUILD_TESTS)
    add_subdirectory(tests/flight_only)  # the flight API unit tests
  endif()
else()
  add_subdirectory(sim_node)
  if(NOT VES_SANITIZE_CORE_ONLY)
    add_subdirectory(lua)
    add_subdirectory(idl)
    add_subdirectory(flight_node)
    add_subdirectory(viewer_node)
    add_subdirectory(sim_node/app)
    add_subdirectory(campaign)  # vescampaign: parameter sweeps and Monte Carlo campaigns
  endif()
  if(VES_BUILD_TESTS)
    add_subdirectory(tests)
    if(NOT VES_SANITIZE AND NOT VES_SANITIZE_CORE_ONLY)
      add_subdirectory(tests/flight_only)  # flight_only_build: a VES_FLIGHT_ONLY=ON tree
    endif()
  endif()
endif()
