# The C++ examples, built with the project so that they keep compiling.
add_executable(selfsimWidgetsDemo widgets_demo.cxx)
target_link_libraries(selfsimWidgetsDemo PRIVATE SelfSim::Mesh SelfSim::Signatures
  SelfSim::Similarity SelfSim::Widgets VTK::CommonCore VTK::CommonDataModel VTK::IOImage
  VTK::InteractionStyle VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS selfsimWidgetsDemo MODULES VTK::InteractionStyle VTK::RenderingOpenGL2)
