# SPDX-License-Identifier: GPL-3.0-or-later
# A client of ParaView's server manager loads the plugin and runs SelfSim proxies.
add_executable(TestSelfSimPlugin TestSelfSimPlugin.cxx)
# Also the filter modules themselves, to compare the proxies' results with a direct run.
target_link_libraries(TestSelfSimPlugin PRIVATE ParaView::RemotingServerManager
  ParaView::RemotingApplication ParaView::RemotingCore SelfSim::Signatures SelfSim::Similarity
  SelfSim::Segmentation VTK::IOXML)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/scratch")
# Every proxy of the XML files (group/name), for the client to create.
set(selfsim_proxy_names "")
file(GLOB selfsim_proxy_files "${CMAKE_SOURCE_DIR}/Filters/*/ParaView/*.xml")
foreach (xml IN LISTS selfsim_proxy_files)
  file(READ "${xml}" text)
  string(REGEX MATCH "<ProxyGroup name=\"([a-z]+)\"" group "${text}")
  set(group "${CMAKE_MATCH_1}")
  string(REGEX MATCHALL "<SourceProxy name=\"[A-Za-z]+\"" proxies "${text}")
  foreach (proxy IN LISTS proxies)
    string(REGEX REPLACE ".*name=\"([A-Za-z]+)\"" "\\1" proxy "${proxy}")
    list(APPEND selfsim_proxy_names "${group}/${proxy}")
  endforeach ()
endforeach ()
add_test(NAME paraview.plugin
  COMMAND TestSelfSimPlugin "$<TARGET_FILE:SelfSimPlugin>" "${CMAKE_SOURCE_DIR}/Data/creature.vtp"
    "${CMAKE_CURRENT_BINARY_DIR}/scratch" ${selfsim_proxy_names})
set_tests_properties(paraview.plugin PROPERTIES LABELS "paraview" PASS_REGULAR_EXPRESSION "PASSED"
  FAIL_REGULAR_EXPRESSION "FAIL:")
add_test(NAME paraview.proxies COMMAND "${Python3_EXECUTABLE}"
  "${CMAKE_CURRENT_SOURCE_DIR}/check_proxies.py" "${CMAKE_SOURCE_DIR}")
set_tests_properties(paraview.proxies PROPERTIES LABELS "paraview")
