# ctest -P script: builds the Debian packages with CPack and checks them without touching the
# system: control fields and contents (dpkg-deb), unpacked into a scratch root (dpkg -x) where
# the programs run on the packaged data, and the declared dependencies resolved against this
# machine's package database (apt-get --simulate, which installs nothing and needs no network).
# Variables: BUILD_DIR (the aar build tree), WORK_DIR (scratch), VERSION (the project's),
# WITH_IG (ON when aar_ig is built).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run(cpack -G DEB --config ${BUILD_DIR}/CPackConfig.cmake -B ${WORK_DIR})
file(GLOB runtime_deb ${WORK_DIR}/aar_${VERSION}_*.deb)
file(GLOB dev_deb ${WORK_DIR}/aar-dev_${VERSION}_*.deb)
if(NOT runtime_deb OR NOT dev_deb)
  message(FATAL_ERROR "cpack made no aar and aar-dev packages in ${WORK_DIR}")
endif()

# control fields
run(dpkg-deb --field ${runtime_deb} Package Version Architecture Depends)
set(control "${run_output}")
foreach(expected "Package: aar" "Version: ${VERSION}" "Architecture: amd64" "libfastrtps2.9"
                 "libfastcdr1" "libyaml-cpp0.7" "libsundials-arkode5" "libc6" "libstdc++6")
  string(FIND "${control}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "aar.deb control has no '${expected}':\n${control}")
  endif()
endforeach()
if(WITH_IG)
  string(FIND "${control}" "libopenscenegraph161" at)
  if(at LESS 0)
    message(FATAL_ERROR "aar.deb does not depend on OpenSceneGraph for aar_ig:\n${control}")
  endif()
endif()
run(dpkg-deb --field ${dev_deb} Package Depends)
foreach(expected "Package: aar-dev" "aar (= ${VERSION})" "libeigen3-dev" "libsundials-dev"
                 "libyaml-cpp-dev" "libcli11-dev" "nlohmann-json3-dev")
  string(FIND "${run_output}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "aar-dev.deb control has no '${expected}':\n${run_output}")
  endif()
endforeach()

# contents
run(dpkg-deb --contents ${runtime_deb})
set(files ./usr/bin/aar_node ./usr/bin/aar_sim ./usr/bin/aar_recorder ./usr/share/aar/idl/aar.idl
          ./usr/share/aar/config/c130_gripen.yaml ./usr/share/aar/config/dds/aar_loopback.xml
          ./usr/share/aar/config/scenarios/approach.yaml)
if(WITH_IG)
  list(APPEND files ./usr/bin/aar_ig)
endif()
foreach(file IN LISTS files)
  string(FIND "${run_output}" "${file}" at)
  if(at LESS 0)
    message(FATAL_ERROR "aar.deb does not contain ${file}")
  endif()
endforeach()
run(dpkg-deb --contents ${dev_deb})
foreach(file ./usr/include/aar/tools/ig/aar_hose_ig.h ./usr/lib/cmake/aar/aarConfig.cmake)
  string(FIND "${run_output}" "${file}" at)
  if(at LESS 0)
    message(FATAL_ERROR "aar-dev.deb does not contain ${file}")
  endif()
endforeach()

# unpacked into a scratch root: the programs run on the packaged data
set(root ${WORK_DIR}/root)
run(dpkg -x ${runtime_deb} ${root})
run(dpkg -x ${dev_deb} ${root})
run(${root}/usr/bin/aar_sim steady --config ${root}/usr/share/aar/config/c130_gripen.yaml --json)
string(FIND "${run_output}" "drogue_trail_m" at)
if(at LESS 0)
  message(FATAL_ERROR "the packaged aar_sim printed no steady state:\n${run_output}")
endif()
run(${root}/usr/bin/aar_node --help)

# the declared dependencies are satisfiable on this Debian system (simulated: nothing installed)
run(apt-get install --simulate --no-download -o Debug::NoLocking=1 ${runtime_deb} ${dev_deb})
string(FIND "${run_output}" "Inst aar " at)
if(at LESS 0)
  message(FATAL_ERROR "apt-get cannot install aar.deb here:\n${run_output}")
endif()
