# aar_ig headless (label ig): Xvfb from Debian, Mesa's llvmpipe. Left out without aar_ig or
# xvfb-run.
find_program(AAR_XVFB_RUN xvfb-run)
if(NOT TARGET aar_ig OR NOT AAR_XVFB_RUN)
  message(STATUS "aar_ig or xvfb-run missing: no image-generator test")
  return()
endif()
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB)  # the test reads the PNG
add_executable(aar_ig_tests aar_ig_test.cpp)
target_include_directories(aar_ig_tests SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(aar_ig_tests PRIVATE aar_node_lib aar_test_support ${OPENSCENEGRAPH_LIBRARIES}
                                           nlohmann_json::nlohmann_json GTest::gtest_main
                                           aar_warnings)
target_compile_definitions(aar_ig_tests PRIVATE
  AAR_NODE_EXE="$<TARGET_FILE:aar_node>" AAR_PLAYER_EXE="$<TARGET_FILE:aar_player>"
  AAR_RECORDER_EXE="$<TARGET_FILE:aar_recorder>" AAR_CONTROL_EXE="$<TARGET_FILE:aar_control>"
  AAR_IG_EXE="$<TARGET_FILE:aar_ig>" XVFB_RUN_EXE="${AAR_XVFB_RUN}")
add_dependencies(aar_ig_tests aar_node aar_player aar_recorder aar_ig)
gtest_discover_tests(aar_ig_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ig FIXTURES_REQUIRED dds RUN_SERIAL TRUE TIMEOUT 180)
