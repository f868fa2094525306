# Installation, the CMake package and the Debian package of aar.
#
# `cmake --install` puts the programs in bin/, the IDL, the DDS profiles, the default configuration
# and scenarios in share/aar/, and a CMake package in lib/cmake/aar/ so that a host or image
# generator vendor writes
#   find_package(aar REQUIRED)
#   target_link_libraries(my_ig PRIVATE aar::hose_ig)   # the dependency-free reconstruction header
#   target_link_libraries(my_tool PRIVATE aar::core)    # the physics, configuration and simulator
# CPack builds the Debian packages aar (programs and data) and aar-dev (headers, libraries, the
# CMake package). Included last from the top CMakeLists.txt: it works on the targets as they are
# defined, whatever library targets aar_core is made of.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(AAR_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/aar)
set(AAR_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/aar)
set(AAR_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/aar)

# aar::hose_ig: tools/ig/aar_hose_ig.h alone (C++17, no dependency): #include "aar_hose_ig.h"
add_library(aar_hose_ig INTERFACE)
add_library(aar::hose_ig ALIAS aar_hose_ig)
target_include_directories(aar_hose_ig INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/tools/ig>
  $<INSTALL_INTERFACE:${AAR_INSTALL_INCLUDEDIR}/tools/ig>)
target_compile_features(aar_hose_ig INTERFACE cxx_std_17)
set_target_properties(aar_hose_ig PROPERTIES EXPORT_NAME hose_ig)

# The project's own library targets aar_core is built from (walked through the link graph, so
# that a split of aar_core into layer libraries needs no change here).
function(aar_collect_library_targets target result)
  set(seen ${${result}})
  if(NOT TARGET ${target} OR target IN_LIST seen)
    return()
  endif()
  get_target_property(imported ${target} IMPORTED)
  get_target_property(aliased ${target} ALIASED_TARGET)
  if(imported OR aliased)
    return()
  endif()
  list(APPEND seen ${target})
  get_target_property(type ${target} TYPE)
  set(links "")
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(direct ${target} LINK_LIBRARIES)
    if(direct)
      list(APPEND links ${direct})
    endif()
  endif()
  get_target_property(interface ${target} INTERFACE_LINK_LIBRARIES)
  if(interface)
    list(APPEND links ${interface})
  endif()
  foreach(link IN LISTS links)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
    if(NOT link MATCHES "^\\$<")
      aar_collect_library_targets(${link} seen)
    endif()
  endforeach()
  set(${result} ${seen} PARENT_SCOPE)
endfunction()

set(aar_library_targets "")
aar_collect_library_targets(aar_core aar_library_targets)
set_target_properties(aar_core PROPERTIES EXPORT_NAME core)

# include folders in the source or build tree hold for the build only; installed, the headers
# are below include/aar with the same relative paths ("core/common/frames.hpp")
foreach(target IN LISTS aar_library_targets)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT dirs)
    continue()
  endif()
  set(rewritten "")
  set(in_tree FALSE)
  foreach(dir IN LISTS dirs)
    if(dir MATCHES "^\\$<")
      list(APPEND rewritten "${dir}")
    else()
      string(FIND "${dir}" "${PROJECT_SOURCE_DIR}" in_source)
      string(FIND "${dir}" "${PROJECT_BINARY_DIR}" in_binary)
      if(in_source EQUAL 0 OR in_binary EQUAL 0)
        list(APPEND rewritten "$<BUILD_INTERFACE:${dir}>")
        set(in_tree TRUE)
      else()
        list(APPEND rewritten "${dir}")
      endif()
    endif()
  endforeach()
  if(in_tree)
    list(APPEND rewritten "$<INSTALL_INTERFACE:${AAR_INSTALL_INCLUDEDIR}>")
  endif()
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${rewritten}")
endforeach()

install(TARGETS ${aar_library_targets} aar_hose_ig
        EXPORT aarTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${AAR_INSTALL_INCLUDEDIR}/core
        COMPONENT dev FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_SOURCE_DIR}/tools/ig/aar_hose_ig.h
        DESTINATION ${AAR_INSTALL_INCLUDEDIR}/tools/ig COMPONENT dev)
install(EXPORT aarTargets NAMESPACE aar:: DESTINATION ${AAR_INSTALL_CMAKEDIR} COMPONENT dev)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/aarConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/aarConfig.cmake
                              INSTALL_DESTINATION ${AAR_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/aarConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/aarConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/aarConfigVersion.cmake
        DESTINATION ${AAR_INSTALL_CMAKEDIR} COMPONENT dev)

# programs (those this build has: without Fast DDS only the offline ones)
set(aar_programs "")
foreach(program aar_node aar_sim aar_flowgen aar_player aar_recorder aar_control aar_bench aar_ig)
  if(TARGET ${program})
    list(APPEND aar_programs ${program})
  endif()
endforeach()
install(TARGETS ${aar_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# the contract and the data the programs read
install(FILES ${PROJECT_SOURCE_DIR}/idl/aar.idl DESTINATION ${AAR_INSTALL_DATADIR}/idl
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/config/c130_gripen.yaml
        DESTINATION ${AAR_INSTALL_DATADIR}/config COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/dds ${PROJECT_SOURCE_DIR}/config/scenarios
                  ${PROJECT_SOURCE_DIR}/config/receivers
        DESTINATION ${AAR_INSTALL_DATADIR}/config COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/integration.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# Debian packages (cpack -G DEB): aar with the programs and data, aar-dev with the headers, the
# libraries and the CMake package. The run-time dependencies are found by dpkg-shlibdeps from the
# programs' shared libraries; the -dev package names what find_package(aar) needs.
set(CPACK_PACKAGE_NAME aar)
set(CPACK_PACKAGE_VENDOR "aar")
set(CPACK_PACKAGE_CONTACT "aar maintainers <aar@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
set(CPACK_STRIP_FILES ON)  # programs without their debug information (static libraries keep it)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME aar)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME aar-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
string(CONCAT CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
       "aar (= ${PROJECT_VERSION}), libeigen3-dev (>= 3.4), libsundials-dev (>= 6.4), "
       "libyaml-cpp-dev, libcli11-dev, nlohmann-json3-dev")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "aar_node (real-time hose-drogue simulator node over DDS), the offline and DDS tools, the IDL, the DDS profiles, the default configuration and scenarios")
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "headers, static libraries and the CMake package (find_package(aar): aar::core, aar::hose_ig)")
include(CPack)
