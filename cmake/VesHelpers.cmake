# Helpers shared by the vesvision targets.

# Warnings for project code (third-party and generated code are built without them).
set(VES_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
    -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2)

function(ves_target_warnings target)
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${VES_WARNINGS}>
                                           $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic>)
endfunction()

# ves_add_module(NAME DIR [LIBS ...]): a static library from every .cpp below DIR.
function(ves_add_module name dir)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/sim_node)
    target_link_libraries(${name} PUBLIC ${ARG_LIBS})
    ves_target_warnings(${name})
  else()  # header-only (or not yet written)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR}/sim_node)
    target_link_libraries(${name} INTERFACE ${ARG_LIBS})
  endif()
endfunction()

# ves_add_tests(DIR LIBS ...): one GoogleTest executable per DIR/*_test.cpp, registered with ctest.
# Each test file is its own executable so that independent modules build and run independently.
function(ves_add_tests dir)
  cmake_parse_arguments(ARG "" "LABEL" "LIBS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  foreach(src ${srcs})
    get_filename_component(stem ${src} NAME_WE)
    add_executable(${stem} ${src})
    target_link_libraries(${stem} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    target_include_directories(${stem} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${stem} PRIVATE
      VES_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      VES_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
    ves_target_warnings(${stem})
    gtest_discover_tests(${stem} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABEL}")
  endforeach()
endfunction()
