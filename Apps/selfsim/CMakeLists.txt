
add_executable(selfsim
  main.cxx
  selfsimAppChart.cxx
  selfsimAppCsv.cxx
  selfsimAppOutput.cxx
  selfsimBatchPipeline.cxx
  selfsimBatchSchedule.cxx
  selfsimCommandBatch.cxx
  selfsimCommandConvert.cxx
  selfsimCommandCurves.cxx
  selfsimCommandFans.cxx
  selfsimCommandInfo.cxx
  selfsimCommandLabel.cxx
  selfsimCommandReduce.cxx
  selfsimCommandRings.cxx
  selfsimCommandSegment.cxx
  selfsimCommandSemantic.cxx
  selfsimCommandSignatures.cxx
  selfsimCommandSimilar.cxx
  selfsimCommandStudy.cxx)
# CLI11 (header-only) costs ~10 s of code per translation unit that includes it: the commands are
# compiled in batches of five (unity build), which keeps the two cores busy and CLI11 compiled four
# times instead of nineteen.
set_target_properties(selfsim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
target_link_libraries(selfsim PRIVATE
  SelfSim::Mesh SelfSim::Signatures SelfSim::Similarity SelfSim::Segmentation SelfSim::Descriptors
  SelfSim::Curves SelfSim::Session SelfSim::Fans SelfSim::Editing SelfSim::Semantic
  VTK::CommonCore
  VTK::CommonDataModel VTK::CommonMisc VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingCore
  VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::IOImage VTK::CommonColor VTK::InteractionStyle CLI11::CLI11 nlohmann_json::nlohmann_json selfsim_command_line
  OpenMP::OpenMP_CXX)
# selfsim batch scales out over MPI ranks through VTK's MPI controller (SELFSIM_MPI).
if (SELFSIM_HAVE_MPI)
  target_link_libraries(selfsim PRIVATE VTK::ParallelMPI VTK::ParallelCore)
  target_compile_definitions(selfsim PRIVATE SELFSIM_HAVE_MPI)
endif ()
vtk_module_autoinit(TARGETS selfsim MODULES VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2
  VTK::RenderingFreeType)
install(TARGETS selfsim RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
