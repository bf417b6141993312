# Finds every dependency of vesvision. A missing one stops configure with the Debian package
# that provides it (scripts/install-deps installs them all).
# With VES_FLIGHT_ONLY only what flight_node needs is looked for: Threads, Fast CDR, Fast DDS,
# fastddsgen, OpenSSL (and GoogleTest with VES_BUILD_TESTS); no pkg-config, Eigen, OpenMP, Lua, netCDF,
# GL or Google Benchmark (docs/flight_api.md, "Building flight_node alone").

# ves_require(FOUND_VAR "what" debian-package [note]): stops configure naming the package.
macro(ves_require found what debian_package)
  if(NOT ${found})
    message(FATAL_ERROR
      "vesvision: ${what} not found. Install the Debian package '${debian_package}' "
      "(apt-get install ${debian_package}) or run scripts/install-deps. ${ARGN}")
  endif()
endmacro()

if(NOT VES_FLIGHT_ONLY)
  find_package(PkgConfig QUIET)
  ves_require(PkgConfig_FOUND "pkg-config" "pkg-config")
endif()

find_package(Threads REQUIRED)

# --- the physics, Lua, netCDF: sim_node only ---------------------------------------------------
if(NOT VES_FLIGHT_ONLY)
  find_package(Eigen3 3.3 QUIET NO_MODULE)
  ves_require(Eigen3_FOUND "Eigen 3" "libeigen3-dev")

  find_package(OpenMP QUIET COMPONENTS CXX C)
  ves_require(OpenMP_CXX_FOUND "OpenMP" "libomp-dev"
              "(With GCC, OpenMP comes with g++ (libgomp): install 'build-essential'.)")

  pkg_check_modules(LUA QUIET IMPORTED_TARGET lua5.4)
  ves_require(LUA_FOUND "Lua 5.4" "liblua5.4-dev")

  pkg_check_modules(NETCDF QUIET IMPORTED_TARGET netcdf)
  ves_require(NETCDF_FOUND "netCDF" "libnetcdf-dev")
endif()

# --- DDS: every node --------------------------------------------------------------------------
find_package(fastcdr QUIET)
ves_require(fastcdr_FOUND "Fast CDR" "libfastcdr-dev")
find_package(fastrtps QUIET)
ves_require(fastrtps_FOUND "Fast DDS (fastrtps)" "libfastrtps-dev")
find_program(FASTDDSGEN_EXECUTABLE fastddsgen)
if(NOT FASTDDSGEN_EXECUTABLE)
  set(FASTDDSGEN_FOUND FALSE)
else()
  set(FASTDDSGEN_FOUND TRUE)
endif()
ves_require(FASTDDSGEN_FOUND "fastddsgen" "fastddsgen")
# Secure mode's preflight check (idl/dds_security.cpp); scripts/ves-pki needs the openssl command.
find_package(OpenSSL QUIET)
ves_require(OPENSSL_FOUND "OpenSSL" "libssl-dev")

# --- GL: viewer_node only -----------------------------------------------------------------------
if(NOT VES_FLIGHT_ONLY)
  set(OpenGL_GL_PREFERENCE GLVND)
  find_package(OpenGL QUIET COMPONENTS OpenGL)
  ves_require(OPENGL_FOUND "OpenGL" "libgl-dev")
  ves_require(OPENGL_GLU_FOUND "GLU" "libglu1-mesa-dev")
  find_package(GLUT QUIET)
  ves_require(GLUT_FOUND "freeglut" "freeglut3-dev")
endif()

if(VES_BUILD_TESTS)
  find_package(GTest QUIET)
  ves_require(GTest_FOUND "GoogleTest" "libgtest-dev")
endif()
# The foreign flight computer of tests/interop (a flight node on Eclipse Cyclone DDS, its types
# from idl/vesvision.idl by Cyclone's idlc): required with the tests, as install-deps installs it,
# so the interoperability of the DDS interface is checked on every machine that runs the tests.
if(VES_BUILD_TESTS AND NOT VES_FLIGHT_ONLY)
  find_package(CycloneDDS QUIET)
  ves_require(CycloneDDS_FOUND "Eclipse Cyclone DDS (CMake package CycloneDDS, idlc)"
              "cyclonedds-dev")
endif()
# The benchmarks measure the physics: not part of a flight-only build.
if(VES_BENCHMARKS AND NOT VES_FLIGHT_ONLY)
  find_package(benchmark QUIET)
  ves_require(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")
endif()
