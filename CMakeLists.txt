cmake_minimum_required(VERSION 3.25)
project(aar VERSION 0.1.0 DESCRIPTION "Real-time air-to-air refuelling hose and drogue simulator node"
        LANGUAGES CXX)

if(PROJECT_SOURCE_DIR STREQUAL PROJECT_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not supported: use a preset (cmake --preset dev) "
                      "or a separate build folder.")
endif()

option(AAR_BUILD_NODE "Build the DDS types, aar_node and the DDS tools (needs Fast DDS)" ON)
option(AAR_BUILD_TESTS "Build the GoogleTest suites and register them with CTest" ON)
option(AAR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(AAR_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(AAR_TEST_PCH "Precompile the test suites' common headers (GoogleTest, Eigen, the standard library)" ON)
set(AAR_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")
option(AAR_BUILD_FUZZERS "Build the libFuzzer harnesses of tests/fuzz (needs Clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# dependencies: Debian 12 packages only (tools/install_deps.sh)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS arkode kinsol nvecserial sunmatrixdense sunmatrixband
             sunlinsoldense sunlinsolband)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# project-wide warnings (STYLE.md); third-party headers come in as SYSTEM through imported targets
add_library(aar_warnings INTERFACE)
target_compile_options(aar_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                              -Wsign-conversion -Wnon-virtual-dtor)
if(AAR_WARNINGS_AS_ERRORS)
  target_compile_options(aar_warnings INTERFACE -Werror)
endif()

if(AAR_SANITIZE)
  add_compile_options(-fsanitize=${AAR_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${AAR_SANITIZE})
endif()

# fuzzing: every library gets coverage instrumentation and ASan + UBSan; the harnesses link
# libFuzzer (tests/fuzz/CMakeLists.txt)
if(AAR_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AAR_BUILD_FUZZERS needs Clang (cmake --preset fuzz)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
if(AAR_BUILD_NODE)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  add_subdirectory(idl)
  add_subdirectory(node)
endif()
add_subdirectory(tools)

if(AAR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(AAR_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

# installation, the CMake package find_package(aar) and the Debian packages
include(cmake/AarInstall.cmake)
