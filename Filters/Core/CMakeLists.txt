# SelfSim::Core: Eigen and the standard library only (no VTK), installed with its headers so
# that kernels can be used, and new modules built, against the installed package.
set(classes
  selfsimDualGraph
  selfsimFiles
  selfsimLabelHistory
  selfsimMeshOperators
  selfsimMeshTopology
  selfsimMultiScaleSignature
  selfsimSurfacePoint)
set(headers
  selfsimError.h
  selfsimGeometryKey.h
  selfsimLabels.h
  selfsimTriangleMesh.h)

vtk_module_add_module(SelfSim::Core
  NOWRAP_CLASSES ${classes}
  NOWRAP_HEADERS ${headers})
vtk_module_link(SelfSim::Core PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
