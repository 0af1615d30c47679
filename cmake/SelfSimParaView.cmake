# SPDX-License-Identifier: GPL-3.0-or-later
# The ParaView plugin's build (SELFSIM_PARAVIEW=ON, preset `paraview`, scripts/setup-paraview.sh):
# SelfSim's filter modules built again against ParaView 5.11's own VTK (9.2), wrapped for
# ParaView's client-server layer, and one plugin. Documentation/Architecture.md "ParaView" says
# why each step below is there.

set(SELFSIM_PARAVIEW_HIERARCHY_DIR "${CMAKE_SOURCE_DIR}/build/paraview-deps/hierarchy" CACHE PATH
  "ParaView's wrap-hierarchy files (unpacked from python3-paraview by scripts/setup-paraview.sh)")
find_path(SELFSIM_PARAVIEW_CONFIG_DIR paraview-config.cmake
  PATHS "${ParaView_DIR}" /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11 NO_DEFAULT_PATH)
if (NOT SELFSIM_PARAVIEW_CONFIG_DIR)
  message(FATAL_ERROR "SelfSim: no ParaView 5.11 CMake package: run scripts/setup-paraview.sh "
    "(apt-get install --no-install-recommends paraview-dev), or set ParaView_DIR.")
endif ()

# 1. Debian's paraview-dev exports targets of python3-paraview (pvpython, the Python modules),
#    which conflicts with python3-vtk9 and so is not installed: CMake's export files stop when a
#    file they name is missing. Declaring every target of those export sets first makes each
#    file return before it checks them (nothing here uses them).
if (NOT EXISTS /usr/bin/pvpython)
  set(shimmed 0)
  foreach (export IN ITEMS ParaViewPython-targets.cmake ParaViewTools-targets.cmake
      vtk/VTKPython-targets.cmake)
    file(STRINGS "${SELFSIM_PARAVIEW_CONFIG_DIR}/${export}" expected
      REGEX "foreach\\(_cmake_expected_target IN ITEMS")
    string(REGEX REPLACE ".*IN ITEMS ([^)]*)\\).*" "\\1" expected "${expected}")
    separate_arguments(expected)
    foreach (target IN LISTS expected)
      if (TARGET "${target}")
        continue ()
      endif ()
      if (target MATCHES "^ParaView::(pvserver|pvdataserver|pvrenderserver|pvbatch|pvpython)$")
        add_executable("${target}" IMPORTED GLOBAL)
        set_target_properties("${target}" PROPERTIES IMPORTED_LOCATION "/usr/bin/${CMAKE_MATCH_1}")
      else ()
        add_library("${target}" MODULE IMPORTED GLOBAL)
      endif ()
      math(EXPR shimmed "${shimmed} + 1")
    endforeach ()
  endforeach ()
  message(STATUS "SelfSim: ${shimmed} ParaView Python and tool targets declared (python3-paraview "
    "is not installed)")
endif ()

# 2. Every executable linking ParaView's RemotingCore links Python3::Python (its PythonUsed);
#    VTK's own search asks only for Development.Module.
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development)

# ParaView's remoting libraries link VTK's rendering, whose imported targets name X11 and GLEW
# targets that only a search for those creates.
find_package(X11 REQUIRED)
find_package(GLEW REQUIRED)

# 3. ParaView without its Qt components (the plugin has no Qt parts; its help pages are off).
find_package(ParaView 5.11 REQUIRED PATHS "${SELFSIM_PARAVIEW_CONFIG_DIR}" NO_DEFAULT_PATH
  COMPONENTS RemotingCore RemotingServerManager RemotingApplication VTKExtensionsCore)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc CommonTransforms
  FiltersCore FiltersExtraction FiltersGeneral FiltersSources IOCore IOGeometry IOLegacy IOPLY IOXML)
message(STATUS "SelfSim: ParaView ${ParaView_VERSION} with VTK ${VTK_VERSION}")

# 4. Wrapping SelfSim's modules reads the hierarchy files of the modules they use; python3-paraview
#    ships those too. Point each imported module at the unpacked copy.
get_directory_property(imported IMPORTED_TARGETS)
set(missing "")
foreach (target IN LISTS imported)
  get_target_property(hierarchy "${target}" INTERFACE_vtk_module_hierarchy)
  if (hierarchy AND NOT EXISTS "${hierarchy}")
    get_filename_component(name "${hierarchy}" NAME)
    if (EXISTS "${SELFSIM_PARAVIEW_HIERARCHY_DIR}/${name}")
      set_target_properties("${target}" PROPERTIES
        INTERFACE_vtk_module_hierarchy "${SELFSIM_PARAVIEW_HIERARCHY_DIR}/${name}")
    else ()
      list(APPEND missing "${name}")
    endif ()
  endif ()
endforeach ()
if (missing)
  list(LENGTH missing count)
  message(FATAL_ERROR "SelfSim: ${count} ParaView wrap-hierarchy files are missing (e.g. "
    "${missing}); run scripts/setup-paraview.sh, which unpacks them into "
    "${SELFSIM_PARAVIEW_HIERARCHY_DIR}.")
endif ()

include(SelfSimDependencies)

# 5. The filter modules (not Widgets: interaction is ParaView's own), built as in the main build.
set(SELFSIM_WRAP_PYTHON OFF)
set(SELFSIM_HAVE_MPI OFF)
# Only the modules the plugin exposes (and what they need) are built.
set(selfsim_plugin_modules SelfSim::Mesh SelfSim::Signatures SelfSim::Similarity
  SelfSim::Segmentation SelfSim::Descriptors SelfSim::Curves SelfSim::Fans SelfSim::Editing
  SelfSim::Semantic)
vtk_module_find_modules(selfsim_module_files "${CMAKE_SOURCE_DIR}/Filters")
vtk_module_scan(
  MODULE_FILES ${selfsim_module_files}
  REQUEST_MODULES ${selfsim_plugin_modules}
  PROVIDES_MODULES selfsim_modules
  WANT_BY_DEFAULT OFF
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${selfsim_modules}
  PACKAGE SelfSimParaView
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/selfsim-paraview"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/SelfSimParaView"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "0")
# VTK 9.2's generated export headers include vtkABINamespace.h (CommonCore), also for Core, the
# module without VTK: it gets CommonCore's include folder (not its library).
target_include_directories(Core PUBLIC
  "$<TARGET_PROPERTY:VTK::CommonCore,INTERFACE_INCLUDE_DIRECTORIES>")

# 6. The plugin (Apps/paraview) and its test client.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_SOURCE_DIR}/Apps/paraview/paraview.plugin"
  PROVIDES_PLUGINS selfsim_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${selfsim_plugins}
  TARGET SelfSim::ParaViewPlugins
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS_FILE_NAME "selfsim.plugins.xml"
  INSTALL_HEADERS OFF
  DISABLE_XML_DOCUMENTATION ON)
if (SELFSIM_BUILD_TESTING)
  enable_testing()
  add_subdirectory("${CMAKE_SOURCE_DIR}/Apps/paraview/Testing"
    "${CMAKE_BINARY_DIR}/Apps/paraview/Testing")
endif ()
