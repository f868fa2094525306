# Interoperability with a second DDS vendor (label interop): Eclipse Cyclone DDS 0.10 peers built
# from idl/aar.idl by Cyclone's own idlc, against a real aar_node. Left out when Cyclone DDS is
# not installed (tools/install_deps.sh installs it, so CI always has it).
find_package(CycloneDDS 0.10 CONFIG QUIET)
find_program(AAR_CYCLONE_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT AAR_CYCLONE_IDLC)
  message(STATUS "Cyclone DDS (cyclonedds-dev, cyclonedds-tools) not found: no interop tests")
  return()
endif()
enable_language(C)

# Cyclone's C types of the contract, generated into the build tree like the Fast DDS ones
set(aar_cyclone_out ${CMAKE_CURRENT_BINARY_DIR}/generated/cyclone)
add_custom_command(
  OUTPUT ${aar_cyclone_out}/aar.c ${aar_cyclone_out}/aar.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${aar_cyclone_out}
  COMMAND ${AAR_CYCLONE_IDLC} -l c -o ${aar_cyclone_out} ${PROJECT_SOURCE_DIR}/idl/aar.idl
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/aar.idl
  COMMENT "idlc (Cyclone DDS) aar.idl"
  VERBATIM)
# generated code is compiled without the project's warning flags (it is not ours to fix)
add_library(aar_cyclone_idl STATIC ${aar_cyclone_out}/aar.c)
target_include_directories(aar_cyclone_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(aar_cyclone_idl PUBLIC CycloneDDS::ddsc)

foreach(peer cyclone_ig_peer cyclone_host_peer)
  add_executable(${peer} ${peer}.cpp)
  target_include_directories(${peer} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${peer} PRIVATE aar_cyclone_idl aar_warnings)
endforeach()

add_executable(aar_interop_tests cyclone_interop_test.cpp)
target_link_libraries(aar_interop_tests PRIVATE aar_node_lib aar_cyclone_idl aar_test_support
                                                nlohmann_json::nlohmann_json GTest::gtest_main
                                                aar_warnings)
target_compile_definitions(aar_interop_tests PRIVATE
  AAR_NODE_EXE="$<TARGET_FILE:aar_node>" AAR_PLAYER_EXE="$<TARGET_FILE:aar_player>"
  AAR_RECORDER_EXE="$<TARGET_FILE:aar_recorder>" AAR_CONTROL_EXE="$<TARGET_FILE:aar_control>"
  CYCLONE_IG_PEER_EXE="$<TARGET_FILE:cyclone_ig_peer>"
  CYCLONE_HOST_PEER_EXE="$<TARGET_FILE:cyclone_host_peer>")
add_dependencies(aar_interop_tests aar_node aar_player aar_recorder cyclone_ig_peer
                 cyclone_host_peer)
gtest_discover_tests(aar_interop_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS interop FIXTURES_REQUIRED dds RUN_SERIAL TRUE TIMEOUT 120)
