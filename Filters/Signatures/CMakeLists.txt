set(classes
  vtkShapeDiameterFunction
  vtkSmoothShapeDiameterSignature)

set(private_sources
  selfsimShapeDiameter.cxx
  selfsimSmoothShapeDiameter.cxx)
set(private_headers
  selfsimShapeDiameter.h
  selfsimSmoothShapeDiameter.h)

vtk_module_add_module(SelfSim::Signatures
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SelfSim::Signatures PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
