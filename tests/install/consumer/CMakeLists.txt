# A host or image-generator vendor's project against an installed aar (tests/install/): the two
# targets of find_package(aar), nothing of aar's source tree.
cmake_minimum_required(VERSION 3.25)
project(aar_consumer LANGUAGES CXX)
find_package(aar 0.1 REQUIRED)
add_executable(aar_consumer main.cpp)
target_link_libraries(aar_consumer PRIVATE aar::core aar::hose_ig)
