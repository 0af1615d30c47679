find_package(GTest REQUIRED)
# The image regression tests use VTK's own machinery (vtkTesting).
find_package(VTK REQUIRED COMPONENTS TestingRendering)
add_subdirectory(Cxx)
# Fuzz targets: replayed on their corpus and regressions in the release and asan builds;
# libFuzzer fuzzers in preset fuzz (SELFSIM_FUZZ), which builds no other test.
add_subdirectory(Fuzz)
if (SELFSIM_FUZZ)
  return ()
endif ()
# The tests of each module, next to it (every Filters/<Module>/Testing/Cxx, so that a new
# module's tests cannot be forgotten).
file(GLOB module_test_lists RELATIVE "${PROJECT_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/Filters/*/Testing/Cxx/CMakeLists.txt"
  "${PROJECT_SOURCE_DIR}/Widgets/Testing/Cxx/CMakeLists.txt")
foreach (test_list IN LISTS module_test_lists)
  string(REPLACE "/Testing/Cxx/CMakeLists.txt" "" folder "${test_list}")
  string(REPLACE "/" "_" binary "${folder}")
  add_subdirectory(
    "${PROJECT_SOURCE_DIR}/${folder}/Testing/Cxx" "${CMAKE_CURRENT_BINARY_DIR}/${binary}")
endforeach ()
add_subdirectory(Apps)
# The ParaView proxies (Filters/*/ParaView/*.xml) match the classes they expose: checked here too,
# where ParaView is not needed; with the Python modules, also against the objects' own defaults.
if (SELFSIM_WRAP_PYTHON)
  add_test(NAME paraview.proxies COMMAND "${Python3_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Apps/paraview/Testing/check_proxies.py" "${PROJECT_SOURCE_DIR}" --objects)
  set_tests_properties(paraview.proxies PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${selfsim_python_destination}")
else ()
  add_test(NAME paraview.proxies COMMAND "${Python3_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Apps/paraview/Testing/check_proxies.py" "${PROJECT_SOURCE_DIR}")
endif ()
set_tests_properties(paraview.proxies PROPERTIES LABELS "paraview")
if (SELFSIM_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()

# Python: `import selfsim` from the build tree with Debian's /usr/bin/python3.
if (SELFSIM_WRAP_PYTHON)
  add_test(NAME python.selfsim
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestSelfSimPython.py")
  set_tests_properties(python.selfsim PROPERTIES LABELS "python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${selfsim_python_destination};SELFSIM_DATA=${PROJECT_SOURCE_DIR}/Data")
  # The PSB workflow guards (skipped without ../shared/data/psb).
  add_test(NAME python.psb_workflow
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPSBWorkflow.py")
  set_tests_properties(python.psb_workflow PROPERTIES LABELS "python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${selfsim_python_destination};SELFSIM_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data;SELFSIM_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/psb-scratch")
  # Renders (needs a display: scripts/test.sh runs CTest under xvfb-run).
  # xvfb-run gives it a display of its own, also when CTest runs outside scripts/test.sh.
  find_program(SELFSIM_XVFB_RUN xvfb-run)
  set(display_launcher "")
  if (SELFSIM_XVFB_RUN)
    set(display_launcher "${SELFSIM_XVFB_RUN}" -a)
  endif ()
  add_test(NAME python.ssds_picture
    COMMAND ${display_launcher} "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestSSDSPicture.py")
  set_tests_properties(python.ssds_picture PROPERTIES LABELS "python;render"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${selfsim_python_destination}")
  # Scenario A from Python, with its before/after pictures (exit 3 if the IoU is below 0.8).
  add_test(NAME python.similarity_scenario
    COMMAND ${display_launcher} "${Python3_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Documentation/examples/similarity_scenario.py"
      "${CMAKE_CURRENT_BINARY_DIR}/similarity_scenario")
  set_tests_properties(python.similarity_scenario PROPERTIES LABELS "python;render"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${selfsim_python_destination}"
    PASS_REGULAR_EXPRESSION "toe dissimilar: IoU with the fingers 0\\.(7[5-9]|8|9)")
  # Cortical surfaces from GIfTI (skipped without ../shared/data/nilearn-fsaverage5).
  add_test(NAME python.cortex
    COMMAND ${display_launcher} "${Python3_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Documentation/examples/cortex.py" "${CMAKE_CURRENT_BINARY_DIR}/cortex")
  set_tests_properties(python.cortex PROPERTIES LABELS "python;render;example"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${selfsim_python_destination}")
  # Mandibles: thickness, a molar's similarity map, landmarks (skipped without the shared data).
  add_test(NAME python.mandible
    COMMAND ${display_launcher} "${Python3_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Documentation/examples/mandible.py" "${CMAKE_CURRENT_BINARY_DIR}/mandible"
      --selfsim "$<TARGET_FILE:selfsim>" --study)
  set_tests_properties(python.mandible PROPERTIES LABELS "python;render;example"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${selfsim_python_destination}")
  # Fans: paint and push the fingertips of the shared collection's hand (skipped without it).
  add_test(NAME python.fans_paint
    COMMAND ${display_launcher} "${Python3_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Documentation/examples/fans_paint.py"
      "${CMAKE_CURRENT_BINARY_DIR}/fans_paint" --size 300)
  set_tests_properties(python.fans_paint PROPERTIES LABELS "python;render;example"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${selfsim_python_destination}"
    PASS_REGULAR_EXPRESSION "picked vertex 2146; [0-9]+ of 7993 vertices similar.*wrote|skipped: no mesh")
endif ()

# The widget examples (C++ and Python) replay a recorded stroke file and must give the same
# similarity counts and the same picture (Testing/Data/Baseline/widgets_demo.png).
find_program(SELFSIM_XVFB_RUN_EXAMPLES xvfb-run)
set(example_launcher "")
if (SELFSIM_XVFB_RUN_EXAMPLES)
  set(example_launcher "${SELFSIM_XVFB_RUN_EXAMPLES}" -a)
endif ()
set(demo_events "${CMAKE_CURRENT_SOURCE_DIR}/Data/widgets_demo_events.txt")
set(demo_regex "similar vertices: 807 of 6890.*similar vertices: 807 of 6890")
add_test(NAME examples.widgets_demo
  COMMAND ${example_launcher} $<TARGET_FILE:selfsimWidgetsDemo> "${PROJECT_SOURCE_DIR}/Data/human_man.obj"
    --play "${demo_events}" --screenshot "${CMAKE_CURRENT_BINARY_DIR}/widgets_demo.png" --size 400)
set_tests_properties(examples.widgets_demo PROPERTIES LABELS "example;render"
  PASS_REGULAR_EXPRESSION "${demo_regex}" FIXTURES_SETUP widgets.demo)
add_test(NAME examples.widgets_demo.image COMMAND selfsimImageRegression
    "${CMAKE_CURRENT_BINARY_DIR}/widgets_demo.png"
    -V "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline/widgets_demo.png"
    -T "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(examples.widgets_demo.image PROPERTIES LABELS "example;image"
  FIXTURES_REQUIRED widgets.demo)
if (SELFSIM_WRAP_PYTHON)
  add_test(NAME examples.widgets_demo.py
    COMMAND ${example_launcher} "${Python3_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Documentation/examples/widgets_demo.py" "${PROJECT_SOURCE_DIR}/Data/human_man.obj"
      --play "${demo_events}" --screenshot "${CMAKE_CURRENT_BINARY_DIR}/widgets_demo_py.png" --size 400)
  set_tests_properties(examples.widgets_demo.py PROPERTIES LABELS "example;python;render"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${selfsim_python_destination}"
    PASS_REGULAR_EXPRESSION "${demo_regex}" FIXTURES_SETUP widgets.demo.py)
  add_test(NAME examples.widgets_demo.py.image COMMAND selfsimImageRegression
    "${CMAKE_CURRENT_BINARY_DIR}/widgets_demo_py.png"
    -V "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline/widgets_demo.png"
    -T "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(examples.widgets_demo.py.image PROPERTIES LABELS "example;python;image"
    FIXTURES_REQUIRED widgets.demo.py)
endif ()

# The installed CMake package: install into the build tree, then configure, build and run a
# consumer project against it.
option(SELFSIM_TEST_INSTALL "Test the installed package with a consumer project" ON)
if (SELFSIM_TEST_INSTALL)
  set(prefix "${CMAKE_BINARY_DIR}/_install")
  set(consumer "${CMAKE_BINARY_DIR}/_consumer")
  add_test(NAME install.tree
    COMMAND "${CMAKE_COMMAND}" --install "${CMAKE_BINARY_DIR}" --prefix "${prefix}")
  add_test(NAME install.consumer.configure
    COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_SOURCE_DIR}/Consumer" -B "${consumer}"
      "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release
      "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}")
  add_test(NAME install.consumer.build COMMAND "${CMAKE_COMMAND}" --build "${consumer}")
  add_test(NAME install.consumer.run COMMAND "${consumer}/consumer" "${PROJECT_SOURCE_DIR}/Data/joint.off")
  set_tests_properties(install.consumer.run PROPERTIES PASS_REGULAR_EXPRESSION "genus 2")
  # A consumer of SelfSim::Core alone (its headers and Eigen).
  set(core_consumer "${CMAKE_BINARY_DIR}/_consumer_core")
  add_test(NAME install.core_consumer.configure
    COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_SOURCE_DIR}/ConsumerCore" -B "${core_consumer}"
      "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release
      "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}")
  add_test(NAME install.core_consumer.build COMMAND "${CMAKE_COMMAND}" --build "${core_consumer}")
  add_test(NAME install.core_consumer.run COMMAND "${core_consumer}/core_consumer")
  set_tests_properties(install.core_consumer.configure PROPERTIES FIXTURES_REQUIRED installed
    FIXTURES_SETUP core_consumer.configured LABELS install)
  set_tests_properties(install.core_consumer.build PROPERTIES
    FIXTURES_REQUIRED core_consumer.configured FIXTURES_SETUP core_consumer.built LABELS install)
  set_tests_properties(install.core_consumer.run PROPERTIES
    FIXTURES_REQUIRED "core_consumer.built;installed" LABELS install
    PASS_REGULAR_EXPRESSION "edges 12 path 4 corner 0 0 1 area 6.9282[0-9]* column 0.5 similar 1 error ''")
  if (SELFSIM_WRAP_PYTHON)
    add_test(NAME install.python COMMAND "${Python3_EXECUTABLE}" -c
      "import selfsim; v = selfsim.vtkMeshValidator(); print(v.GetClassName(), selfsim.__file__)")
    set_tests_properties(install.python PROPERTIES FIXTURES_REQUIRED installed LABELS install
      ENVIRONMENT "PYTHONPATH=${prefix}/${selfsim_python_destination}"
      PASS_REGULAR_EXPRESSION "vtkMeshValidator ${prefix}")
  endif ()
  set_tests_properties(install.tree PROPERTIES FIXTURES_SETUP installed LABELS install)
  set_tests_properties(install.consumer.configure PROPERTIES FIXTURES_REQUIRED installed
    FIXTURES_SETUP consumer.configured LABELS install)
  set_tests_properties(install.consumer.build PROPERTIES FIXTURES_REQUIRED consumer.configured
    FIXTURES_SETUP consumer.built LABELS install)
  set_tests_properties(install.consumer.run PROPERTIES FIXTURES_REQUIRED "consumer.built;installed"
    LABELS install)
endif ()
