set(classes
  vtkLabelSelectedCells
  vtkSimilarityMap
  vtkSimilarityModel)

set(private_sources
  selfsimSimilarityModel.cxx
  selfsimSimilarityModelFile.cxx)
set(private_headers
  selfsimSimilarityModel.h
  selfsimSimilarityModelInternals.h)

vtk_module_add_module(SelfSim::Similarity
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
# LBFGSpp (header-only, Debian liblbfgspp-dev) has no CMake package; it lives in /usr/include.
vtk_module_link(SelfSim::Similarity PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json
  OpenMP::OpenMP_CXX)
