# selfsim-studio: the interactive app (plain VTK render window, the SelfSim widgets).
add_executable(selfsim-studio
  selfsimStudio.cxx
  selfsimStudioCache.cxx
  selfsimStudioChart.cxx
  selfsimStudioFans.cxx
  selfsimStudioKeys.cxx
  selfsimStudioSemantic.cxx
  selfsimStudioMain.cxx)
target_link_libraries(selfsim-studio PRIVATE
  SelfSim::Core SelfSim::Mesh SelfSim::Signatures SelfSim::Similarity SelfSim::Segmentation
  SelfSim::Curves SelfSim::Session SelfSim::Fans SelfSim::Editing SelfSim::Semantic SelfSim::Widgets
  VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::ChartsCore
  VTK::FiltersCore VTK::IOImage VTK::IOXML VTK::InteractionStyle VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2 VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2
  VTK::ViewsContext2D CLI11::CLI11 selfsim_command_line)
vtk_module_autoinit(TARGETS selfsim-studio MODULES VTK::InteractionStyle VTK::RenderingContextOpenGL2
  VTK::RenderingOpenGL2 VTK::RenderingFreeType)
install(TARGETS selfsim-studio RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
