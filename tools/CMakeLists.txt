# Command-line tools. What every program's command line shares is core/app (aar_app, in aar_core).

# aar_sim: its subcommands in a library (the tests use its run writer), main() on top
file(GLOB aar_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aar_sim/*.cpp)
list(FILTER aar_sim_sources EXCLUDE REGEX ".*/aar_sim/main\\.cpp$")
add_library(aar_sim_lib STATIC ${aar_sim_sources})
target_include_directories(aar_sim_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aar_sim_lib PUBLIC aar_core Threads::Threads PRIVATE aar_warnings)
add_executable(aar_sim aar_sim/main.cpp)
target_link_libraries(aar_sim PRIVATE aar_sim_lib aar_core aar_warnings)

# aar_flowgen: receiver flow-field tables from a potential-flow model (DESIGN §4.4)
add_library(aar_flowgen_lib STATIC aar_flowgen/geometry_file.cpp aar_flowgen/table_check.cpp)
target_include_directories(aar_flowgen_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aar_flowgen_lib PUBLIC aar_core PRIVATE yaml-cpp aar_warnings)
add_executable(aar_flowgen aar_flowgen/main.cpp)
target_link_libraries(aar_flowgen PRIVATE aar_flowgen_lib aar_core aar_warnings)

# Google Benchmark programs (DESIGN §9): every tools/bench/*_bench.cpp goes into aar_core_bench
if(AAR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB aar_core_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
  add_executable(aar_core_bench ${aar_core_bench_sources})
  target_link_libraries(aar_core_bench PRIVATE aar_core benchmark::benchmark aar_warnings)
  target_compile_definitions(aar_core_bench PRIVATE AAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# DDS tools: the scenario player and the output recorder (need Fast DDS)
if(AAR_BUILD_NODE)
  # the DDS samples as tools/ig/aar_hose_ig.h's types, for the IGs built on Fast DDS
  add_library(aar_ig_convert STATIC ig/ig_convert.cpp)
  target_include_directories(aar_ig_convert PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(aar_ig_convert PUBLIC aar_node_lib PRIVATE aar_warnings)
  add_executable(aar_player aar_player/main.cpp)
  target_link_libraries(aar_player PRIVATE aar_node_lib aar_warnings)
  add_executable(aar_control aar_control/main.cpp)
  target_link_libraries(aar_control PRIVATE aar_node_lib aar_warnings)
  add_executable(aar_recorder aar_recorder/main.cpp)
  target_link_libraries(aar_recorder PRIVATE aar_ig_convert aar_node_lib aar_warnings)
  # the reference image generator (OpenSceneGraph)
  add_subdirectory(aar_ig)
endif()

# aar_bench's soak accounting without DDS (tested in aar_tools_tests)
add_library(aar_bench_lib STATIC aar_bench/frame_tally.cpp)
target_include_directories(aar_bench_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aar_bench_lib PRIVATE aar_warnings)

# aar_bench: loop wake-up latency, step compute time and DDS latency (DESIGN §9)
if(AAR_BUILD_NODE)
  add_executable(aar_bench aar_bench/main.cpp)
  target_link_libraries(aar_bench PRIVATE aar_node_lib aar_bench_lib aar_warnings)
  target_compile_definitions(aar_bench PRIVATE AAR_NODE_EXE="$<TARGET_FILE:aar_node>"
    AAR_PLAYER_EXE="$<TARGET_FILE:aar_player>" AAR_RECORDER_EXE="$<TARGET_FILE:aar_recorder>")
  add_dependencies(aar_bench aar_node aar_player aar_recorder)
endif()
