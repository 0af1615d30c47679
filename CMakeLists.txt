cmake_minimum_required(VERSION 3.16)
project(SelfSim VERSION 0.1.0 LANGUAGES C CXX)

# Shape self-similarity on triangle meshes: VTK modules, Python wrapping, the selfsim app.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # The Python extension only gets its SOABI suffix when a build type is set.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries (required for the Python modules)" ON)
option(SELFSIM_WRAP_PYTHON "Build the selfsim Python package" ON)
option(SELFSIM_BUILD_TESTING "Build the tests" ON)
option(SELFSIM_BUILD_BENCHMARKS "Build the benchmarks" ON)
# Preset fuzz: the fuzz targets as libFuzzer fuzzers (clang), and nothing else of the tests or apps.
option(SELFSIM_FUZZ "Build Testing/Fuzz as libFuzzer fuzzers (clang; preset fuzz)" OFF)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Output layout of the build tree mirrors the install tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# The ParaView plugin is a second build of the same modules against ParaView's own VTK (its own
# preset and folder: scripts/setup-paraview.sh); it replaces everything below.
option(SELFSIM_PARAVIEW "Build the ParaView plugin against ParaView 5.11's VTK (its own build)" OFF)
if (SELFSIM_PARAVIEW)
  include(SelfSimParaView)
  return()
endif ()

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonTransforms
  FiltersCore FiltersExtraction FiltersGeneral FiltersSources
  IOCore IOGeometry IOImage IOLegacy IOPLY IOXML
  ChartsCore CommonColor InteractionStyle InteractionWidgets ViewsContext2D RenderingCore
  RenderingContext2D
  RenderingContextOpenGL2
  RenderingOpenGL2 RenderingFreeType
  WrappingPythonCore
  OPTIONAL_COMPONENTS ParallelMPI ParallelCore)
# `selfsim batch` over MPI ranks (Debian's VTK ships VTK::ParallelMPI with OpenMPI). Without it,
# or with SELFSIM_MPI off, the project builds and batch runs serially or in shards.
option(SELFSIM_MPI "Build selfsim batch with MPI (when VTK::ParallelMPI is found)" ON)
set(SELFSIM_HAVE_MPI OFF)
if (SELFSIM_MPI AND TARGET VTK::ParallelMPI)
  set(SELFSIM_HAVE_MPI ON)
  find_program(SELFSIM_MPIEXEC NAMES mpirun mpiexec)
elseif (SELFSIM_MPI)
  message(STATUS "SelfSim: VTK::ParallelMPI not found: selfsim batch without MPI")
endif ()
include(SelfSimDependencies)

set(selfsim_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/SelfSim")
set(selfsim_python_destination "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")

# --- VTK modules ------------------------------------------------------------------------------
vtk_module_find_modules(selfsim_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Widgets")
vtk_module_scan(
  MODULE_FILES ${selfsim_module_files}
  PROVIDES_MODULES selfsim_modules
  WANT_BY_DEFAULT ON
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${selfsim_modules}
  INSTALL_EXPORT SelfSim
  PACKAGE SelfSim
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/selfsim"
  CMAKE_DESTINATION "${selfsim_cmake_destination}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/SelfSim"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "0")

# --- Python package -----------------------------------------------------------------------------
if (SELFSIM_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
  vtk_module_wrap_python(
    MODULES ${selfsim_modules}
    TARGET SelfSim::Python
    WRAPPED_MODULES selfsim_python_modules
    INSTALL_EXPORT SelfSimPython
    PYTHON_PACKAGE "selfsim"
    MODULE_DESTINATION "${selfsim_python_destination}"
    CMAKE_DESTINATION "${selfsim_cmake_destination}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC OFF
    INSTALL_HEADERS OFF)
  # The package's __init__ imports every wrapped module so that `from selfsim import vtkX` works.
  set(selfsim_python_imports "")
  foreach (module IN LISTS selfsim_python_modules)
    get_property(library_name TARGET "${module}" PROPERTY "INTERFACE_vtk_module_library_name")
    string(APPEND selfsim_python_imports "from .${library_name} import *\n")
  endforeach ()
  configure_file(cmake/selfsim__init__.py.in
    "${CMAKE_BINARY_DIR}/${selfsim_python_destination}/selfsim/__init__.py" @ONLY)
  install(FILES "${CMAKE_BINARY_DIR}/${selfsim_python_destination}/selfsim/__init__.py"
    DESTINATION "${selfsim_python_destination}/selfsim")
endif ()

# --- CMake package for consumers: find_package(SelfSim) -> SelfSim::Mesh ...--------------------
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/SelfSimConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${selfsim_cmake_destination}/SelfSimConfig.cmake"
  INSTALL_DESTINATION "${selfsim_cmake_destination}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${selfsim_cmake_destination}/SelfSimConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${selfsim_cmake_destination}/SelfSimConfig.cmake"
  "${CMAKE_BINARY_DIR}/${selfsim_cmake_destination}/SelfSimConfigVersion.cmake"
  DESTINATION "${selfsim_cmake_destination}")

if (NOT SELFSIM_FUZZ)
  add_subdirectory(Apps)
  add_subdirectory(Documentation/examples)
endif ()

if (SELFSIM_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
