# aar_node_lib: the real-time loop, DDS I/O, input conditioning, health (DESIGN.md §5).
file(GLOB_RECURSE aar_node_lib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER aar_node_lib_sources EXCLUDE REGEX ".*/main\\.cpp$")
add_library(aar_node_lib STATIC ${aar_node_lib_sources})
target_include_directories(aar_node_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aar_node_lib PUBLIC aar_core aar_idl fastrtps fastcdr Threads::Threads
                                   PRIVATE aar_warnings)
target_compile_definitions(aar_node_lib PUBLIC
  AAR_DEFAULT_QOS_PROFILE="${PROJECT_SOURCE_DIR}/config/dds/aar_loopback.xml")

# the node executable (DESIGN.md §8)
add_executable(aar_node main.cpp)
target_link_libraries(aar_node PRIVATE aar_node_lib aar_warnings)
