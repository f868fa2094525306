# libFuzzer harnesses (AAR_BUILD_FUZZERS, preset fuzz): one per input the programs read from
# outside: the configuration and scenario files, the receiver flow table, the tanker trajectory,
# the --set options, and the node's DDS inputs through the CDR deserialiser into the input conditioning. Each is also a
# CTest test (label fuzz) that replays its seed corpus (tests/fuzz/corpus/<name>) and then runs a
# fixed number of mutated inputs; new inputs go to the build tree, never into the sources.
set(AAR_FUZZ_RUNS 20000 CACHE STRING "Executions of each fuzz harness in its CTest test")
set(aar_fuzz_config ${PROJECT_SOURCE_DIR}/tests/data/test_config.yaml)

function(aar_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} aar_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE AAR_FUZZ_CONFIG="${aar_fuzz_config}")
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  file(MAKE_DIRECTORY ${work})
  # -rss_limit_mb: the loaders' own bounds keep every input far below it; -timeout: an input
  # takes well under 0.1 s, and 5 s leaves room for a shared machine's scheduling stalls
  add_test(NAME ${name}
           COMMAND ${name} -runs=${AAR_FUZZ_RUNS} -max_len=65536 -timeout=5 -rss_limit_mb=1024
                   -seed=1 ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

aar_fuzzer(config_fuzz LIBS aar_core_loading)
aar_fuzzer(scenario_fuzz LIBS aar_core_loading)
aar_fuzzer(flow_table_fuzz LIBS aar_core_loading)
aar_fuzzer(trajectory_fuzz LIBS aar_core_loading)
aar_fuzzer(set_fuzz LIBS aar_core_loading)
if(AAR_BUILD_NODE)
  aar_fuzzer(input_fuzz LIBS aar_node_lib)
endif()
