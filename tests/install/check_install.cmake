# ctest -P script: installs the build tree into a scratch prefix, checks what is there, runs the
# installed aar_sim on the installed configuration, then configures, builds and runs a vendor's
# project (consumer/) against the installed CMake package.
# Variables: BUILD_DIR (the aar build tree), WORK_DIR (scratch), SOURCE_DIR (this folder),
# GENERATOR (CMake generator of the consumer), WITH_NODE (ON when the DDS programs are built).
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
set(files bin/aar_sim bin/aar_flowgen share/aar/idl/aar.idl
             share/aar/config/c130_gripen.yaml share/aar/config/dds/aar_loopback.xml
             share/aar/config/dds/aar_network.xml share/aar/config/dds/cyclone_loopback.xml
             share/aar/config/scenarios/approach.yaml share/aar/config/receivers/gripen_c_flow.txt
             include/aar/tools/ig/aar_hose_ig.h include/aar/core/common/frames.hpp
             include/aar/core/sim/modal_simulator.hpp lib/cmake/aar/aarConfig.cmake
             lib/cmake/aar/aarConfigVersion.cmake lib/cmake/aar/aarTargets.cmake
             share/doc/aar/integration.md)
if(WITH_NODE)
  list(APPEND files bin/aar_node bin/aar_player bin/aar_recorder bin/aar_control bin/aar_bench)
endif()
foreach(file IN LISTS files)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()

# the installed programs run on the installed data alone
run(${prefix}/bin/aar_sim steady --config ${prefix}/share/aar/config/c130_gripen.yaml --json)
if(NOT run_output MATCHES "drogue_trail_m")
  message(FATAL_ERROR "aar_sim steady printed no drogue_trail_m:\n${run_output}")
endif()
if(WITH_NODE)
  run(${prefix}/bin/aar_node --help)
endif()

# a vendor's project: find_package(aar), aar::core and aar::hose_ig
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/consumer -B ${WORK_DIR}/consumer -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(${WORK_DIR}/consumer/aar_consumer ${prefix}/share/aar/config/c130_gripen.yaml)
message(STATUS "${run_output}")
