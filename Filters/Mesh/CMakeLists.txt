# Public VTK classes (wrapped for Python, installed).
set(classes
  vtkFreeSurferAnnotationReader
  vtkFreeSurferAnnotationWriter
  vtkFreeSurferMorphometryReader
  vtkFreeSurferSurfaceReader
  vtkFreeSurferSurfaceWriter
  vtkGIfTIDataReader
  vtkGIfTIReader
  vtkGIfTIWriter
  vtkHeatGeodesicDistance
  vtkMeshReader
  vtkMeshValidator
  vtkMeshWriter
  vtkOFFReader
  vtkOFFWriter)

# The one VTK bridge (vtkPolyData <-> Core's TriangleMesh, the multi-scale arrays, the geometry
# key): installed, not wrapped, so that every module and consumer converts the same way.
set(bridge_classes
  selfsimMultiScaleArrays
  selfsimPolyDataConversion)

# Numerical kernels of this module (namespace selfsim, Eigen types, no VTK) and the private VTK
# glue of the GIfTI classes (selfsimGiftiPolyData): private.
set(private_sources
  selfsimFreeSurfer.cxx
  selfsimGifti.cxx
  selfsimGiftiPolyData.cxx
  selfsimHeatGeodesics.cxx
  selfsimIntrinsicDelaunay.cxx
  selfsimMeshValidation.cxx
  selfsimRayCaster.cxx)
set(private_headers
  selfsimFreeSurfer.h
  selfsimGifti.h
  selfsimGiftiPolyData.h
  selfsimHeatGeodesics.h
  selfsimIntrinsicDelaunay.h
  selfsimMeshValidation.h
  selfsimRayCaster.h)

vtk_module_add_module(SelfSim::Mesh
  CLASSES ${classes}
  NOWRAP_CLASSES ${bridge_classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SelfSim::Mesh PRIVATE Eigen3::Eigen embree OpenMP::OpenMP_CXX selfsim::gifti)
