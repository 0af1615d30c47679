set(classes
  vtkCohortReduction
  vtkDescriptorReduction
  vtkDescriptorSensitivity
  vtkDescriptorStability
  vtkRingDescriptors)

set(private_sources
  selfsimCurvature.cxx
  selfsimDescriptorReduction.cxx
  selfsimDescriptorStudy.cxx
  selfsimRingDescriptors.cxx
  selfsimRings.cxx)
set(private_headers
  selfsimCurvature.h
  selfsimDescriptorReduction.h
  selfsimDescriptorStudy.h
  selfsimRingDescriptors.h
  selfsimRings.h)

vtk_module_add_module(SelfSim::Descriptors
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SelfSim::Descriptors PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json
  OpenMP::OpenMP_CXX)
