# viewer_node: the remote 3-D OpenGL viewer (issue 7, docs/viewer.md).
#
#   ves_viewer_core  the pure scene model, HUD layout, image files, options, demo scenes
#                    (no GL, no DDS calls: unit-tested in tests/viewer_node)
#   ves_viewer_gl    the OpenGL renderer (freeglut + GLU)
#   ves_viewer_link  the DDS subscriber/publisher (ves_dds)
#   viewer_node      the program
find_package(ZLIB QUIET)
ves_require(ZLIB_FOUND "zlib (PNG frames)" "zlib1g-dev")

add_library(ves_viewer_core STATIC viewer_model.cpp hud_layout.cpp image_file.cpp
                                   viewer_options.cpp demo_scene.cpp)
target_include_directories(ves_viewer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# ves_dds only for the DdsConfig struct of the options (no DDS calls in this library); ves_io
# for the one key-bindings table (sim_node/io/key_bindings.hpp).
target_link_libraries(ves_viewer_core PUBLIC ves_messages ves_dds ves_io PRIVATE ZLIB::ZLIB)
ves_target_warnings(ves_viewer_core)

add_library(ves_viewer_gl STATIC renderer.cpp)
target_link_libraries(ves_viewer_gl PUBLIC ves_viewer_core OpenGL::GL OpenGL::GLU GLUT::GLUT)
ves_target_warnings(ves_viewer_gl)

add_library(ves_viewer_link STATIC scene_link.cpp)
target_link_libraries(ves_viewer_link PUBLIC ves_viewer_core ves_dds)
ves_target_warnings(ves_viewer_link)

add_executable(viewer_node viewer_main.cpp)
target_link_libraries(viewer_node PRIVATE ves_viewer_gl ves_viewer_link)
ves_target_warnings(viewer_node)
