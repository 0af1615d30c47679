# The interactor widgets: recorded event streams replayed under a display (xvfb-run), an image
# baseline.
add_executable(TestWidgets TestWidgets.cxx)
target_link_libraries(TestWidgets PRIVATE selfsimTestSupport selfsimRegressionImage SelfSim::Widgets
  GTest::gtest_main VTK::InteractionStyle VTK::RenderingOpenGL2 VTK::RenderingCore
  VTK::InteractionWidgets)
target_compile_definitions(TestWidgets PRIVATE
  SELFSIM_BASELINE_DIR="${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
vtk_module_autoinit(TARGETS TestWidgets MODULES VTK::InteractionStyle VTK::RenderingOpenGL2)
gtest_discover_tests(TestWidgets DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cxx;image")
