# SPDX-License-Identifier: GPL-3.0-or-later
# A client of ParaView's server manager loads the plugin and runs SelfSim proxies.
add_executable(TestSelfSimPlugin TestSelfSimPlugin.cxx)
target_link_libraries(TestSelfSimPlugin PRIVATE ParaView::RemotingServerManager
  ParaView::RemotingApplication ParaView::RemotingCore)
add_test(NAME paraview.plugin
  COMMAND TestSelfSimPlugin "$<TARGET_FILE:SelfSimPlugin>" "${CMAKE_SOURCE_DIR}/Data/hand_lowres.obj")
set_tests_properties(paraview.plugin PROPERTIES LABELS "paraview" PASS_REGULAR_EXPRESSION "PASSED"
  FAIL_REGULAR_EXPRESSION "FAIL:")
