# SPDX-License-Identifier: GPL-3.0-or-later
# The SelfSim ParaView plugin: the filter modules built against ParaView's VTK
# (cmake/SelfSimParaView.cmake), wrapped for the client-server layer, with the proxies kept next to
# the modules they expose (Filters/<Module>/ParaView/*.xml).
file(GLOB selfsim_proxies "${CMAKE_SOURCE_DIR}/Filters/*/ParaView/*.xml")
paraview_add_plugin(SelfSimPlugin
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES ${selfsim_plugin_modules}
  SERVER_MANAGER_XML ${selfsim_proxies}
  XML_DOCUMENTATION OFF)
