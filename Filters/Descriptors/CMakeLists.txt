set(classes
  vtkRingDescriptors)

set(private_sources
  selfsimCurvature.cxx
  selfsimRingDescriptors.cxx
  selfsimRings.cxx)
set(private_headers
  selfsimCurvature.h
  selfsimRingDescriptors.h
  selfsimRings.h)

vtk_module_add_module(SelfSim::Descriptors
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SelfSim::Descriptors PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
