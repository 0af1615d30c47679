set(classes
  vtkMinCutSegmentation)

set(private_sources
  selfsimInstanceSplit.cxx
  selfsimMinCut.cxx
  selfsimSegmentFamilies.cxx)
set(private_headers
  selfsimInstanceSplit.h
  selfsimMinCut.h
  selfsimSegmentFamilies.h)

vtk_module_add_module(SelfSim::Segmentation
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
# BK maxflow (Debian libmaxflow-dev, GPL-3), found with pkg-config at the top level.
vtk_module_link(SelfSim::Segmentation PRIVATE Eigen3::Eigen PkgConfig::MAXFLOW OpenMP::OpenMP_CXX)
