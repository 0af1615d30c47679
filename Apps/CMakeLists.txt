add_subdirectory(selfsim)
