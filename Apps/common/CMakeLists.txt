# What selfsim and selfsim-studio share about the command line: diagnostics as one line each and
# the refusal to write over an input.
add_library(selfsim_command_line STATIC selfsimCommandLine.cxx)
target_include_directories(selfsim_command_line PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(selfsim_command_line PUBLIC VTK::CommonCore CLI11::CLI11)
set_target_properties(selfsim_command_line PROPERTIES POSITION_INDEPENDENT_CODE ON)
