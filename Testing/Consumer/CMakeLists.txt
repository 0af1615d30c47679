# A tiny project that uses an installed SelfSim through find_package (tested by CTest).
cmake_minimum_required(VERSION 3.16)
project(SelfSimConsumer LANGUAGES CXX)
find_package(SelfSim REQUIRED)
add_executable(consumer main.cxx)
target_link_libraries(consumer PRIVATE SelfSim::Mesh)
