# viewer_node tests (label viewer):
#   viewer_model_test   the pure scene model, HUD geometry, image files, options, demo scenes
#   viewer_xvfb_test    end to end under Xvfb + Mesa llvmpipe: fake_scene_pub -> viewer_node,
#                       screenshots checked by pixel analysis (each test its own X server and
#                       DDS domain 211..221)
add_executable(viewer_model_test viewer_model_test.cpp)
# ves_io: the viewer's defaults of seed Table 1 options (fog) are checked against sim_node's
# option registry.
target_link_libraries(viewer_model_test PRIVATE ves_viewer_core ves_io GTest::gtest
                      GTest::gtest_main)
ves_target_warnings(viewer_model_test)
gtest_discover_tests(viewer_model_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS viewer)

# A stand-in sim that publishes the demo Scenes and answers keys (tests, benchmarks, docs).
add_executable(fake_scene_pub fake_scene_pub.cpp)
target_link_libraries(fake_scene_pub PRIVATE ves_viewer_link)
ves_target_warnings(fake_scene_pub)

find_program(VES_XVFB_EXECUTABLE Xvfb)
if(VES_XVFB_EXECUTABLE)
  add_executable(viewer_xvfb_test viewer_xvfb_test.cpp)
  add_dependencies(viewer_xvfb_test viewer_node fake_scene_pub sim_node)
  target_link_libraries(viewer_xvfb_test PRIVATE ves_viewer_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(viewer_xvfb_test PRIVATE
    VIEWER_NODE="$<TARGET_FILE:viewer_node>" FAKE_SCENE_PUB="$<TARGET_FILE:fake_scene_pub>"
    SIM_NODE="$<TARGET_FILE:sim_node>")
  ves_target_warnings(viewer_xvfb_test)
  gtest_discover_tests(viewer_xvfb_test DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS viewer TIMEOUT 120)
else()
  message(WARNING "vesvision: Xvfb not found: the viewer pixel tests are skipped "
                  "(apt-get install xvfb)")
endif()
