find_package(CLI11 REQUIRED)

add_executable(selfsim
  main.cxx
  selfsimAppOutput.cxx
  selfsimCommandConvert.cxx
  selfsimCommandInfo.cxx
  selfsimCommandReduce.cxx
  selfsimCommandRings.cxx
  selfsimCommandSegment.cxx
  selfsimCommandSignatures.cxx
  selfsimCommandSimilar.cxx
  selfsimCommandStudy.cxx)
target_link_libraries(selfsim PRIVATE
  SelfSim::Mesh SelfSim::Signatures SelfSim::Similarity SelfSim::Segmentation SelfSim::Descriptors
  VTK::CommonCore
  VTK::CommonDataModel VTK::CommonMisc CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS selfsim RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
