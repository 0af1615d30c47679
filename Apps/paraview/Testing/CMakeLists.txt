# SPDX-License-Identifier: GPL-3.0-or-later
# A client of ParaView's server manager loads the plugin and runs SelfSim proxies.
add_executable(TestSelfSimPlugin TestSelfSimPlugin.cxx)
# Also the filter modules themselves, to compare the proxies' results with a direct run.
target_link_libraries(TestSelfSimPlugin PRIVATE ParaView::RemotingServerManager
  ParaView::RemotingApplication ParaView::RemotingCore SelfSim::Signatures SelfSim::Similarity
  SelfSim::Segmentation VTK::IOXML)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_test(NAME paraview.plugin
  COMMAND TestSelfSimPlugin "$<TARGET_FILE:SelfSimPlugin>" "${CMAKE_SOURCE_DIR}/Data/creature.vtp"
    "${CMAKE_CURRENT_BINARY_DIR}/scratch")
set_tests_properties(paraview.plugin PROPERTIES LABELS "paraview" PASS_REGULAR_EXPRESSION "PASSED"
  FAIL_REGULAR_EXPRESSION "FAIL:")
