find_package(CLI11 REQUIRED)
add_subdirectory(common)
add_subdirectory(selfsim)
add_subdirectory(studio)
