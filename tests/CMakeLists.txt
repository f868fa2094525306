# GoogleTest suites registered with CTest. One test file per source file, same stem
# (core/x/y.cpp <-> tests/core/x/y_test.cpp). Exact reference solutions live in tests/exact/.
include(GoogleTest)

# The suites' common headers, precompiled once per suite: GoogleTest, Eigen and the standard
# library are most of a test file's compile time (3 s of a small test file's 4.5 s at -O2 on the
# project's 2-vCPU machine; 40 % less per file with them precompiled). A file still names every
# header it uses: .ci/tidy parses each file on its own includes, and AAR_TEST_PCH=OFF builds the
# suites without.
set(aar_test_pch_headers <gtest/gtest.h> <Eigen/Dense> <algorithm> <chrono> <cmath> <cstdio>
                         <filesystem> <fstream> <limits> <memory> <numbers> <string> <thread>
                         <vector>)
function(aar_test_pch target)
  if(AAR_TEST_PCH)
    target_precompile_headers(${target} PRIVATE ${aar_test_pch_headers})
    # GCC 12 loses the system-header mark of code inlined from a precompiled <string> and then
    # reports its known -O2 false positives in std::string's operator+ (array-bounds,
    # stringop-overflow, stringop-overread, restrict) at tests that build a path from two strings
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow
                                               -Wno-stringop-overread
                                               -Wno-restrict)
    endif()
  endif()
endfunction()

# helpers shared by the suites (running programs, counting allocations)
file(GLOB aar_test_support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(FILTER aar_test_support_sources EXCLUDE REGEX "_test\\.cpp$")
add_library(aar_test_support STATIC ${aar_test_support_sources})
target_include_directories(aar_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aar_test_support PUBLIC GTest::gtest PRIVATE aar_warnings)
target_compile_definitions(aar_test_support PUBLIC
  AAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AAR_BINARY_DIR="${PROJECT_BINARY_DIR}")

file(GLOB_RECURSE aar_core_test_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/exact/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*_test.cpp)
add_executable(aar_core_tests ${aar_core_test_sources})
aar_test_pch(aar_core_tests)
target_link_libraries(aar_core_tests PRIVATE aar_core aar_test_support GTest::gtest_main
                                             aar_warnings)
# suites named *Long (long adaptive runs of the reference model) carry the label `long`: the ci
# test preset leaves them out, `ctest --preset long` runs them (docs/validation.md quotes them)
gtest_discover_tests(aar_core_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Long.*"
                     PROPERTIES LABELS core)
gtest_discover_tests(aar_core_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*Long.*"
                     PROPERTIES LABELS long)

file(GLOB_RECURSE aar_tools_test_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/tools/*_test.cpp)
list(FILTER aar_tools_test_sources EXCLUDE REGEX ".*/tools/aar_ig/.*")  # DDS and X: tools/aar_ig/
list(FILTER aar_tools_test_sources EXCLUDE REGEX ".*/tools/ig/ig_convert_test\\.cpp$")  # DDS
add_executable(aar_tools_tests ${aar_tools_test_sources})
aar_test_pch(aar_tools_tests)
target_link_libraries(aar_tools_tests PRIVATE aar_core aar_sim_lib aar_flowgen_lib aar_bench_lib
                                              aar_test_support
                                              GTest::gtest_main aar_warnings)
target_compile_definitions(aar_tools_tests PRIVATE AAR_SIM_EXE="$<TARGET_FILE:aar_sim>"
                                                   AAR_FLOWGEN_EXE="$<TARGET_FILE:aar_flowgen>")
add_dependencies(aar_tools_tests aar_sim aar_flowgen)
gtest_discover_tests(aar_tools_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS tools)

if(AAR_BUILD_NODE)
  # stale shared-memory segments of a killed Fast DDS process break later runs: clean first
  find_program(AAR_FASTDDS_CLI fastdds)
  if(AAR_FASTDDS_CLI)
    add_test(NAME dds_shm_clean COMMAND ${AAR_FASTDDS_CLI} shm clean)
    set_tests_properties(dds_shm_clean PROPERTIES FIXTURES_SETUP dds LABELS node)
  endif()
  file(GLOB_RECURSE aar_node_test_sources CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/node/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/idl/*_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/tools/ig/ig_convert_test.cpp)
  list(FILTER aar_node_test_sources EXCLUDE REGEX ".*/node/e2e/.*")
  add_executable(aar_node_tests ${aar_node_test_sources})
  aar_test_pch(aar_node_tests)
  target_link_libraries(aar_node_tests PRIVATE aar_ig_convert aar_node_lib aar_test_support GTest::gtest_main
                                               aar_warnings)
  gtest_discover_tests(aar_node_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS node FIXTURES_REQUIRED dds RUN_SERIAL TRUE)

  # end-to-end tests over DDS on loopback: node, player and recorder as separate processes,
  # each test bounded in time and stopping by itself (label e2e, about a minute in all;
  # `ctest -LE e2e` leaves them out)
  file(GLOB aar_node_e2e_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/node/e2e/*_test.cpp)
endif()
if(AAR_BUILD_NODE AND aar_node_e2e_sources)
  add_executable(aar_node_e2e_tests ${aar_node_e2e_sources})
  aar_test_pch(aar_node_e2e_tests)
  target_link_libraries(aar_node_e2e_tests PRIVATE aar_node_lib aar_test_support GTest::gtest_main
                                                   aar_warnings)
  target_compile_definitions(aar_node_e2e_tests PRIVATE
    AAR_NODE_EXE="$<TARGET_FILE:aar_node>" AAR_PLAYER_EXE="$<TARGET_FILE:aar_player>"
    AAR_RECORDER_EXE="$<TARGET_FILE:aar_recorder>" AAR_CONTROL_EXE="$<TARGET_FILE:aar_control>")
  add_dependencies(aar_node_e2e_tests aar_node aar_player aar_recorder aar_control)
  gtest_discover_tests(aar_node_e2e_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS e2e FIXTURES_REQUIRED dds RUN_SERIAL TRUE
                                  TIMEOUT 120)
endif()

# a one-minute soak (label soak): aar_bench soak's pass marks are its exit code (node RSS flat
# after the warm-up, every HoseState delivered to one of its two readers and in order, neither
# reader losing more than 0.1 % inside itself, a clean stop); the domain
# follows AAR_TEST_DOMAIN_OFFSET as the other DDS tests' do
if(AAR_BUILD_NODE)
  add_test(NAME soak_one_minute
           COMMAND sh -c "exec \"$0\" soak --minutes 1 --config \"$1\" --scenario \"$2\" --domain $((69 + \${AAR_TEST_DOMAIN_OFFSET:-0}))"
                   $<TARGET_FILE:aar_bench> ${CMAKE_CURRENT_SOURCE_DIR}/data/test_config.yaml
                   ${PROJECT_SOURCE_DIR}/config/scenarios/straight.yaml)
  set_tests_properties(soak_one_minute PROPERTIES LABELS soak FIXTURES_REQUIRED dds RUN_SERIAL TRUE
                                                  TIMEOUT 180)
endif()

# a second DDS vendor against the node (label interop; tests/interop/), the image generator
# headless (label ig; tests/tools/aar_ig/)
if(AAR_BUILD_NODE)
  add_subdirectory(interop)
  add_subdirectory(tools/aar_ig)
endif()
# the installed tree, a vendor's project against it, the Debian packages (label install)
add_subdirectory(install)

# the layers of docs/DESIGN.md §2: no source includes a layer above its own; the second test
# shows the check rejects a physics header that reaches into the simulation layer
add_test(NAME include_layers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
add_test(NAME include_layers_reject_an_upward_include
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/layer_violation
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(include_layers include_layers_reject_an_upward_include
                     PROPERTIES LABELS format)
set_tests_properties(include_layers_reject_an_upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "core/hose/reaches_up.hpp includes core/sim/sim_io.hpp")

# formatting is part of the test run: .clang-format is the single source of truth
find_program(AAR_CLANG_FORMAT NAMES clang-format clang-format-14)
if(AAR_CLANG_FORMAT)
  add_test(NAME clang_format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${AAR_CLANG_FORMAT}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
  set_tests_properties(clang_format PROPERTIES LABELS format)
endif()
