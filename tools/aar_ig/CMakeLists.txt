# aar_ig: the reference image generator on OpenSceneGraph (libopenscenegraph-dev). Left out when
# OpenSceneGraph is not installed (tools/install_deps.sh installs it, so CI always has it).
find_package(OpenSceneGraph 3.6 QUIET COMPONENTS osgViewer osgText osgDB osgGA)
if(NOT OpenSceneGraph_FOUND)
  message(STATUS "OpenSceneGraph (libopenscenegraph-dev) not found: no aar_ig")
  return()
endif()
add_executable(aar_ig main.cpp)
target_include_directories(aar_ig SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(aar_ig PRIVATE aar_ig_convert aar_node_lib ${OPENSCENEGRAPH_LIBRARIES}
                                     aar_warnings)
