set(classes
  vtkFanSimilarityMap)

vtk_module_add_module(SelfSim::Editing
  CLASSES ${classes})
vtk_module_link(SelfSim::Editing PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
