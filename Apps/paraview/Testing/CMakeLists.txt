# SPDX-License-Identifier: GPL-3.0-or-later
# A client of ParaView's server manager loads the plugin and runs SelfSim proxies.
add_executable(TestSelfSimPlugin TestSelfSimPlugin.cxx SelfSimPluginTesting.h)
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
  string(REGEX MATCHALL "<(Source|Writer)Proxy name=\"[A-Za-z]+\"" proxies "${text}")
  foreach (proxy IN LISTS proxies)
    string(REGEX REPLACE ".*name=\"([A-Za-z]+)\"" "\\1" proxy "${proxy}")
    list(APPEND selfsim_proxy_names "${group}/${proxy}")
  endforeach ()
endforeach ()
add_test(NAME paraview.plugin
  COMMAND TestSelfSimPlugin "$<TARGET_FILE:SelfSimPlugin>" "${CMAKE_SOURCE_DIR}/Data/creature.vtp"
    "${CMAKE_CURRENT_BINARY_DIR}/scratch" ${selfsim_proxy_names})
# ParaView's own errors (ERR| in its log: a property its object refuses) fail it too.
set_tests_properties(paraview.plugin PROPERTIES LABELS "paraview" PASS_REGULAR_EXPRESSION "PASSED"
  FAIL_REGULAR_EXPRESSION "FAIL:;ERR\\|")
add_test(NAME paraview.proxies COMMAND "${Python3_EXECUTABLE}"
  "${CMAKE_CURRENT_SOURCE_DIR}/check_proxies.py" "${CMAKE_SOURCE_DIR}")
set_tests_properties(paraview.proxies PROPERTIES LABELS "paraview")

# The plugin in ParaView's own application: a client writes a state (reader -> SSDS -> similarity
# map in two render views), which the paraview GUI opens with the plugin loaded by name, under
# xvfb-run; scripts/paraview-screenshot.sh takes the README's picture of the same state.
add_executable(SelfSimPluginScene SelfSimPluginScene.cxx SelfSimPluginTesting.h)
target_link_libraries(SelfSimPluginScene PRIVATE ParaView::RemotingViews
  ParaView::RemotingServerManager ParaView::RemotingApplication ParaView::RemotingCore VTK::IOXML)
find_program(SELFSIM_XVFB_RUN xvfb-run)
find_program(SELFSIM_PARAVIEW_APP paraview)
set(selfsim_scene "${CMAKE_CURRENT_BINARY_DIR}/scratch/selfsim-scene.pvsm")
if (SELFSIM_XVFB_RUN)
  set(launcher "${SELFSIM_XVFB_RUN}" -a -s "-screen 0 1600x1000x24")
  add_test(NAME paraview.scene
    COMMAND ${launcher} "$<TARGET_FILE:SelfSimPluginScene>" "$<TARGET_FILE:SelfSimPlugin>"
      "${CMAKE_SOURCE_DIR}/Data/creature.vtp" "${CMAKE_CURRENT_BINARY_DIR}/scratch"
      "${selfsim_scene}")
  set_tests_properties(paraview.scene PROPERTIES LABELS "paraview" FIXTURES_SETUP paraview_scene
    PASS_REGULAR_EXPRESSION "PASSED" FAIL_REGULAR_EXPRESSION "FAIL:;ERR\\|")
  if (SELFSIM_PARAVIEW_APP)
    # Without the plugin the state's SelfSim proxies are unknown: ERR| lines, a failure.
    add_test(NAME paraview.gui
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run-paraview.sh" "${ParaView_VERSION}"
        "--plugin-search-paths=$<TARGET_FILE_DIR:SelfSimPlugin>" --plugins=SelfSimPlugin
        "--state=${selfsim_scene}"
        "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/select-similarity-map.xml" --exit)
    set_tests_properties(paraview.gui PROPERTIES LABELS "paraview" FIXTURES_REQUIRED paraview_scene
      TIMEOUT 180 FAIL_REGULAR_EXPRESSION "ERR\\||critical")
  endif ()
endif ()
