set(classes
  vtkSimilaritySession)

vtk_module_add_module(SelfSim::Session
  CLASSES ${classes})
vtk_module_link(SelfSim::Session PRIVATE Eigen3::Eigen)
