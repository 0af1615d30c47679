# GoogleTest suites, one executable per area, each test registered with CTest.
include(GoogleTest)

set(selfsim_scratch_dir "${CMAKE_CURRENT_BINARY_DIR}/scratch")
file(MAKE_DIRECTORY "${selfsim_scratch_dir}")

# Image regression tests with VTK's machinery (vtkTesting, VTK::TestingRendering).
add_library(selfsimRegressionImage STATIC selfsimRegressionImage.cxx)
target_link_libraries(selfsimRegressionImage PUBLIC VTK::CommonCore VTK::IOImage VTK::TestingRendering)
target_include_directories(selfsimRegressionImage PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_library(selfsimTestSupport STATIC selfsimTestMeshes.cxx)
target_link_libraries(selfsimTestSupport PUBLIC SelfSim::Core SelfSim::Mesh SelfSim::Signatures
  SelfSim::Similarity SelfSim::Segmentation SelfSim::Descriptors SelfSim::Curves SelfSim::Session
  SelfSim::Fans SelfSim::Editing SelfSim::Semantic Eigen3::Eigen VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonTransforms VTK::FiltersCore VTK::FiltersGeneral)
target_compile_definitions(selfsimTestSupport PUBLIC
  SELFSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  SELFSIM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  SELFSIM_SCRATCH_DIR="${selfsim_scratch_dir}")
target_include_directories(selfsimTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

# selfsim_add_gtests(Test...): one GoogleTest executable per file Test<...>.cxx of the calling
# folder (the tests live next to what they test: Filters/<Module>/Testing/Cxx, Widgets/Testing/
# Cxx), each test registered with CTest.
function (selfsim_add_gtests)
  foreach (test IN LISTS ARGN)
    add_executable(${test} "${CMAKE_CURRENT_SOURCE_DIR}/${test}.cxx")
    target_link_libraries(${test} PRIVATE selfsimTestSupport GTest::gtest_main OpenMP::OpenMP_CXX)
    gtest_discover_tests(${test} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cxx")
  endforeach ()
endfunction ()

add_executable(TestRegressionImage TestRegressionImage.cxx)
target_link_libraries(TestRegressionImage PRIVATE selfsimTestSupport selfsimRegressionImage
  GTest::gtest_main VTK::IOImage)
target_compile_definitions(TestRegressionImage PRIVATE
  SELFSIM_BASELINE_DIR="${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
gtest_discover_tests(TestRegressionImage DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cxx;image")

# The image regression test of the rendering tests that write a PNG (Testing/Apps, examples).
add_executable(selfsimImageRegression selfsimImageRegression.cxx)
target_link_libraries(selfsimImageRegression PRIVATE selfsimRegressionImage)
