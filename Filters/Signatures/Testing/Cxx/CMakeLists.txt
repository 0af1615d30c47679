selfsim_add_gtests(TestLaplaceBeltrami TestShapeDiameter TestSmoothShapeDiameter
  TestSpectralSignatures)

# Against CGAL's sdf_values (CGAL is GPL-3, like SelfSim).
find_package(CGAL REQUIRED)
add_executable(TestShapeDiameterCGAL TestShapeDiameterCGAL.cxx)
target_link_libraries(TestShapeDiameterCGAL PRIVATE selfsimTestSupport GTest::gtest_main CGAL::CGAL)
gtest_discover_tests(TestShapeDiameterCGAL DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cxx")
