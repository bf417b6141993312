# The physics core and its companions. The core (ves_physics) never includes DDS, Lua or GL
# headers; tests/physics/core_purity_test checks it.

add_library(ves_common INTERFACE)
target_include_directories(ves_common INTERFACE ${PROJECT_SOURCE_DIR}/sim_node)
target_link_libraries(ves_common INTERFACE Eigen3::Eigen)

ves_add_module(ves_integrators physics/integrators LIBS ves_common)
ves_add_module(ves_electric physics/electric LIBS ves_common)
ves_add_module(ves_thermal physics/thermal LIBS ves_common)
ves_add_module(ves_bodies physics/bodies LIBS ves_integrators OpenMP::OpenMP_CXX)
ves_add_module(ves_string physics/string LIBS ves_common ves_electric ves_thermal OpenMP::OpenMP_CXX)
# The string engine's hot loops (string_rig_step.cpp) vectorise only when comparisons may be
# if-converted (-fno-trapping-math: nothing here reads FP exception flags) and sqrt needs no errno
# branch (-fno-math-errno). Neither changes a computed value (no reassociation, no contraction:
# -ffp-contract=off stays), so results are bitwise those of the default flags.
target_compile_options(ves_string PRIVATE -fno-math-errno -fno-trapping-math)

# The whole physics core as one target.
add_library(ves_physics INTERFACE)
target_link_libraries(ves_physics INTERFACE ves_integrators ves_bodies ves_string ves_electric ves_thermal)

if(NOT VES_SANITIZE_CORE_ONLY)
  ves_add_module(ves_environment environment LIBS ves_common)
  ves_add_module(ves_io io LIBS ves_common PkgConfig::NETCDF)
endif()
