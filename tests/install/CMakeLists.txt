# The installed tree and the Debian packages (label install; cmake/AarInstall.cmake): each test
# works in its own scratch folder of the build tree and touches nothing outside it.
add_test(NAME install_tree_and_consumer_project
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_tree
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DGENERATOR=${CMAKE_GENERATOR}
                 -DWITH_NODE=${AAR_BUILD_NODE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install_tree_and_consumer_project PROPERTIES LABELS install TIMEOUT 600)

find_program(AAR_DPKG_DEB dpkg-deb)
find_program(AAR_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(AAR_DPKG_DEB AND AAR_DPKG_SHLIBDEPS AND AAR_BUILD_NODE)
  if(TARGET aar_ig)
    set(with_ig ON)
  else()
    set(with_ig OFF)
  endif()
  add_test(NAME debian_packages
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/debian -DVERSION=${PROJECT_VERSION}
                   -DWITH_IG=${with_ig} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.cmake)
  set_tests_properties(debian_packages PROPERTIES LABELS install TIMEOUT 600)
endif()
