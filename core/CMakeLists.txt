# The core, in layers (docs/DESIGN.md §2). Each layer is a library that links only the layers
# below it, so a call upward is a link error (the layer checks below) and an include upward fails
# the include-direction test (tests/check_layers.cmake):
#   aar_core_common   core/common: frames, units, quadrature, errors
#   aar_core_physics  core/{atmosphere,solver,flow,drogue,hose}: each with its own Params
#   aar_core_sim      core/sim: environment, simulators, scenario kinematics
#   aar_core_loading  core/config: YAML schema, Config -> Params, files, tables
#   aar_core_app      core/app: program boundary and command lines
# aar_core (alias aar::core) is all of them. No DDS, no threads, no I/O in the step path.

function(aar_core_layer name)
  cmake_parse_arguments(ARG "" "" "DIRS;PUBLIC;PRIVATE" ${ARGN})
  set(sources "")
  foreach(dir IN LISTS ARG_DIRS)
    file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} aar_warnings)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

aar_core_layer(aar_core_common DIRS common PUBLIC Eigen3::Eigen)
# debug builds check the real-time contract mechanically (core/common/realtime_check.hpp)
target_compile_definitions(aar_core_common PUBLIC $<$<CONFIG:Debug>:EIGEN_RUNTIME_NO_MALLOC>)

aar_core_layer(aar_core_physics DIRS atmosphere solver flow drogue hose
               PUBLIC aar_core_common SUNDIALS::arkode SUNDIALS::kinsol SUNDIALS::nvecserial
                      SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixband
                      SUNDIALS::sunlinsolband)
aar_core_layer(aar_core_sim DIRS sim PUBLIC aar_core_physics)
aar_core_layer(aar_core_loading DIRS config PUBLIC aar_core_sim PRIVATE yaml-cpp)
aar_core_layer(aar_core_app DIRS app PUBLIC aar_core_loading CLI11::CLI11 nlohmann_json::nlohmann_json
               PRIVATE yaml-cpp)

add_library(aar_core INTERFACE)
add_library(aar::core ALIAS aar_core)
target_link_libraries(aar_core INTERFACE aar_core_app)

# layer checks: every object of a layer linked against that layer's own dependencies only, so that
# a call into a layer above is an undefined reference here
set(aar_layer_check_main ${CMAKE_CURRENT_BINARY_DIR}/aar_layer_check_main.cpp)
file(WRITE ${aar_layer_check_main} "int main() { return 0; }\n")
function(aar_layer_check layer)
  add_executable(${layer}_check ${aar_layer_check_main})
  target_link_libraries(${layer}_check PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${layer}>" ${ARGN})
endfunction()
aar_layer_check(aar_core_common Eigen3::Eigen)
aar_layer_check(aar_core_physics aar_core_common)
aar_layer_check(aar_core_sim aar_core_physics)
aar_layer_check(aar_core_loading aar_core_sim yaml-cpp)
