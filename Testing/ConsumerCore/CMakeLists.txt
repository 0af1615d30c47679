# A project that uses only SelfSim::Core's installed headers (Eigen, no VTK in its code): the
# kernels' conventions are usable without the VTK layer (tested by CTest).
cmake_minimum_required(VERSION 3.16)
project(SelfSimCoreConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(SelfSim REQUIRED)
add_executable(core_consumer main.cxx)
target_link_libraries(core_consumer PRIVATE SelfSim::Core)
