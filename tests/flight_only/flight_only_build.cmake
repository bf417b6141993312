# flight_only_build (cmake -P): configures SOURCE_DIR with -DVES_FLIGHT_ONLY=ON in a fresh
# temporary tree, builds only the flight_node target and checks that
#   * configure looked for none of Eigen, OpenMP, Lua, netCDF, OpenGL/GLU/GLUT, Google Benchmark
#     (no cache entry of theirs, no mention in the configure output);
#   * sim_node/, lua/, viewer_node/ were not added;
#   * flight_node --help and --list-algorithms work (both built-in algorithms present).
# Inputs: SOURCE_DIR, GENERATOR, C_COMPILER, CXX_COMPILER, JOBS, FULL_CACHE (the calling full
# tree's CMakeCache.txt: the same cache check must find those packages there).
# The temporary tree is removed on success and kept (path printed) on failure.

foreach(var SOURCE_DIR GENERATOR C_COMPILER CXX_COMPILER JOBS FULL_CACHE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "flight_only_build.cmake: -D${var}=... missing")
  endif()
endforeach()

# A cache entry name of one of the packages a flight-only configure must not look for,
# e.g. Eigen3_DIR, OpenMP_CXX_FLAGS, LUA_FOUND, pkgcfg_lib_NETCDF_netcdf, GLUT_glut_LIBRARY.
set(forbidden_entry
    "(^|\n)[A-Za-z0-9_]*(Eigen3|OpenMP_|LUA_|NETCDF|netCDF|OPENGL_|GLUT|benchmark_DIR)[A-Za-z0-9_.-]*:")

# The check must be able to fail: the full tree did look for them.
file(READ ${FULL_CACHE} full_cache)
string(REGEX MATCH "${forbidden_entry}" hit "${full_cache}")
if(NOT hit)
  message(FATAL_ERROR "self-check: no Eigen/Lua/netCDF/GL entry found in the full tree's cache "
                      "${FULL_CACHE}; the pattern of this test is out of date")
endif()

if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
  set(tmp_root "$ENV{TMPDIR}")
else()
  set(tmp_root /tmp)
endif()
string(RANDOM LENGTH 10 ALPHABET 0123456789 suffix)
set(tree ${tmp_root}/ves_flight_only_${suffix})
file(REMOVE_RECURSE ${tree})

# fail(message): stop, keeping the tree for inspection.
macro(fail)
  message(FATAL_ERROR "flight_only_build: " ${ARGN} "\n(tree kept: ${tree})")
endmacro()

string(TIMESTAMP t0 "%s")
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${tree} -G ${GENERATOR}
          -DVES_FLIGHT_ONLY=ON -DCMAKE_BUILD_TYPE=Release
          -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  OUTPUT_VARIABLE configure_log ERROR_VARIABLE configure_log RESULT_VARIABLE rc)
file(WRITE ${tree}/configure.log "${configure_log}")
if(NOT rc EQUAL 0)
  fail("configure with -DVES_FLIGHT_ONLY=ON failed (${rc}):\n${configure_log}")
endif()
string(TIMESTAMP t1 "%s")

# --- what configure looked for --------------------------------------------------------------
file(READ ${tree}/CMakeCache.txt cache)
if(NOT cache MATCHES "(^|\n)VES_FLIGHT_ONLY:BOOL=ON")
  fail("VES_FLIGHT_ONLY:BOOL=ON not in ${tree}/CMakeCache.txt")
endif()
string(REGEX MATCHALL "${forbidden_entry}" hits "${cache}")
if(hits)
  string(REGEX REPLACE "[\n:]" "" hits "${hits}")
  list(JOIN hits ", " hits)
  fail("the flight-only configure looked for a physics/Lua/netCDF/GL package, "
       "cache entries: ${hits}")
endif()
# Whole words only ("lua" also occurs in "evaluate").
string(TOLOWER "${configure_log}" log_lower)
foreach(word eigen openmp lua netcdf opengl glut freeglut benchmark)
  if(log_lower MATCHES "(^|[^a-z])${word}")
    fail("the flight-only configure output mentions '${word}':\n${configure_log}")
  endif()
endforeach()
foreach(dir sim_node lua viewer_node tests/physics)
  if(EXISTS ${tree}/${dir})
    fail("${dir}/ was added to the flight-only tree (${tree}/${dir} exists)")
  endif()
endforeach()

# --- build only flight_node -----------------------------------------------------------------
execute_process(COMMAND ${CMAKE_COMMAND} --build ${tree} -j${JOBS} --target flight_node
                OUTPUT_VARIABLE build_log ERROR_VARIABLE build_log RESULT_VARIABLE rc)
file(WRITE ${tree}/build.log "${build_log}")
if(NOT rc EQUAL 0)
  fail("cmake --build ${tree} --target flight_node failed (${rc}):\n${build_log}")
endif()
string(TIMESTAMP t2 "%s")

set(exe ${tree}/flight_node/flight_node)
execute_process(COMMAND ${exe} --help OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "usage: flight_node" OR NOT out MATCHES "--qos-file")
  fail("${exe} --help: exit ${rc}, stdout:\n${out}\nstderr:\n${err}")
endif()
execute_process(COMMAND ${exe} --list-algorithms OUTPUT_VARIABLE out ERROR_VARIABLE err
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "constant_voltage" OR NOT out MATCHES "spin_control")
  fail("${exe} --list-algorithms: exit ${rc}, stdout:\n${out}\nstderr:\n${err}")
endif()

math(EXPR configure_s "${t1} - ${t0}")
math(EXPR build_s "${t2} - ${t1}")
message(STATUS "flight_only_build: configure ${configure_s} s, build flight_node ${build_s} s")
file(REMOVE_RECURSE ${tree})
