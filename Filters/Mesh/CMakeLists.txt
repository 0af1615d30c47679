# Public VTK classes (wrapped for Python, installed).
set(classes
  vtkHeatGeodesicDistance
  vtkMeshReader
  vtkMeshValidator
  vtkMeshWriter
  vtkOFFReader
  vtkOFFWriter)

# Numerical kernels (namespace selfsim, Eigen types, no VTK) and the VTK bridge: private.
set(private_sources
  selfsimFiles.cxx
  selfsimHeatGeodesics.cxx
  selfsimMeshOperators.cxx
  selfsimMeshTopology.cxx
  selfsimMeshValidation.cxx
  selfsimPolyDataConversion.cxx
  selfsimRayCaster.cxx)
set(private_headers
  selfsimFiles.h
  selfsimHeatGeodesics.h
  selfsimMeshOperators.h
  selfsimMeshTopology.h
  selfsimMeshValidation.h
  selfsimPolyDataConversion.h
  selfsimRayCaster.h
  selfsimTriangleMesh.h)

vtk_module_add_module(SelfSim::Mesh
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SelfSim::Mesh PRIVATE Eigen3::Eigen embree OpenMP::OpenMP_CXX)
