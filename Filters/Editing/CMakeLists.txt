set(classes
  vtkFanSimilarityMap
  vtkSimilarityDeform
  vtkSimilarityFilter
  vtkSimilarityPaint
  vtkWeightedEdit)

set(private_sources
  selfsimEditingInputs.cxx
  selfsimWeightedEdit.cxx)
set(private_headers
  selfsimEditingInputs.h
  selfsimWeightedEdit.h)

vtk_module_add_module(SelfSim::Editing
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SelfSim::Editing PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
