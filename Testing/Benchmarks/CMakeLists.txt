# Benchmarks (Google Benchmark). Each compares SelfSim with a named peer in the same run.
# They share the test meshes (selfsimTestSupport: SELFSIM_DATA_DIR, SELFSIM_SHARED_DATA_DIR and
# SELFSIM_SCRATCH_DIR come with it).
find_package(benchmark REQUIRED)
find_package(CGAL REQUIRED)

add_executable(BenchMesh BenchMesh.cxx)
target_link_libraries(BenchMesh PRIVATE selfsimTestSupport SelfSim::Mesh Eigen3::Eigen OpenMP::OpenMP_CXX
  benchmark::benchmark CGAL::CGAL VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(BenchMesh PRIVATE CGAL_EIGEN3_ENABLED)

# A smoke run on a small synthetic mesh, so that the benchmark itself stays working.
add_test(NAME bench.mesh.smoke
  COMMAND BenchMesh --benchmark_filter=sphere2562 --benchmark_min_time=0.01 --benchmark_repetitions=1)
set_tests_properties(bench.mesh.smoke PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "ratio CGAL/SelfSim")

add_executable(BenchSignatures BenchSignatures.cxx)
target_link_libraries(BenchSignatures PRIVATE selfsimTestSupport SelfSim::Mesh SelfSim::Signatures Eigen3::Eigen
  OpenMP::OpenMP_CXX CGAL::CGAL VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(BenchSignatures PRIVATE CGAL_EIGEN3_ENABLED)
add_test(NAME bench.signatures.smoke COMMAND BenchSignatures --quick)
set_tests_properties(bench.signatures.smoke PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "ratio CGAL/SelfSim.*ssds")

# Eigenpairs against SciPy's eigsh (Debian python3-scipy), run from Python in one process.
if (SELFSIM_WRAP_PYTHON)
  add_test(NAME bench.eigen_scipy.smoke COMMAND "${Python3_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/bench_eigen_scipy.py" --quick)
  set_tests_properties(bench.eigen_scipy.smoke PROPERTIES LABELS "bench"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${selfsim_python_destination}"
    PASS_REGULAR_EXPRESSION "ratio SciPy/SelfSim")
endif ()

add_executable(BenchSimilarity BenchSimilarity.cxx)
target_link_libraries(BenchSimilarity PRIVATE selfsimTestSupport SelfSim::Mesh SelfSim::Similarity Eigen3::Eigen
  OpenMP::OpenMP_CXX VTK::CommonCore VTK::CommonDataModel)
add_test(NAME bench.similarity.smoke COMMAND BenchSimilarity --quick)
set_tests_properties(bench.similarity.smoke PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "pair loops")

add_executable(BenchSegmentation BenchSegmentation.cxx)
target_link_libraries(BenchSegmentation PRIVATE selfsimTestSupport SelfSim::Mesh
  SelfSim::Segmentation Eigen3::Eigen OpenMP::OpenMP_CXX VTK::CommonCore VTK::CommonDataModel)
add_test(NAME bench.segmentation.smoke COMMAND BenchSegmentation --quick)
set_tests_properties(bench.segmentation.smoke PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "ratio VTK/SelfSim")

add_executable(BenchDescriptors BenchDescriptors.cxx)
target_link_libraries(BenchDescriptors PRIVATE selfsimTestSupport SelfSim::Descriptors
  OpenMP::OpenMP_CXX VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeneral)
add_test(NAME bench.descriptors.smoke COMMAND BenchDescriptors --quick)
set_tests_properties(bench.descriptors.smoke PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "whole catalogue")

add_executable(BenchCurves BenchCurves.cxx)
target_link_libraries(BenchCurves PRIVATE selfsimTestSupport SelfSim::Mesh SelfSim::Curves Eigen3::Eigen
  OpenMP::OpenMP_CXX VTK::CommonCore VTK::CommonDataModel)
add_test(NAME bench.curves.smoke COMMAND BenchCurves --quick)
set_tests_properties(bench.curves.smoke PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "suggestions \\(best energy [-+.e0-9]+\\): [0-9.]+ ms")

# Picking and painting on 1.3M faces against vtkCellPicker with a locator.
add_executable(BenchWidgets BenchWidgets.cxx)
target_link_libraries(BenchWidgets PRIVATE selfsimTestSupport SelfSim::Widgets VTK::CommonCore
  VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchWidgets MODULES VTK::RenderingOpenGL2)
add_test(NAME bench.widgets.smoke COMMAND BenchWidgets --quick)
set_tests_properties(bench.widgets.smoke PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "ratio peer/brush [0-9.]+")

add_executable(BenchFans BenchFans.cxx)
target_link_libraries(BenchFans PRIVATE selfsimTestSupport SelfSim::Fans SelfSim::Mesh Eigen3::Eigen
  OpenMP::OpenMP_CXX VTK::CommonCore)
add_test(NAME bench.fans.smoke COMMAND BenchFans --quick)
set_tests_properties(bench.fans.smoke PROPERTIES LABELS "bench" PASS_REGULAR_EXPRESSION "fans/s")

add_executable(BenchEditing BenchEditing.cxx)
target_link_libraries(BenchEditing PRIVATE selfsimTestSupport SelfSim::Semantic SelfSim::Editing
  SelfSim::Mesh VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore)
add_test(NAME bench.editing.smoke COMMAND BenchEditing --quick)
set_tests_properties(bench.editing.smoke PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "smooth \\(weight 1.*ratio [0-9.]+.*edit extrude")

add_executable(BenchSemantic BenchSemantic.cxx)
target_link_libraries(BenchSemantic PRIVATE selfsimTestSupport SelfSim::Semantic SelfSim::Mesh
  VTK::CommonCore VTK::CommonDataModel)
add_test(NAME bench.semantic.smoke COMMAND BenchSemantic --quick)
set_tests_properties(bench.semantic.smoke PROPERTIES LABELS "bench"
  PASS_REGULAR_EXPRESSION "icosphere +[0-9]+ +[0-9]+ +3 ")
