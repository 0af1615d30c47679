set(classes
  vtkSemanticCorrespondence
  vtkSemanticDistanceMap
  vtkSemanticLabelReader
  vtkSemanticSignature)

set(private_sources
  selfsimExactGeodesics.cxx
  selfsimSemanticDescriptor.cxx
  selfsimSemanticMetric.cxx
  selfsimSemanticSegments.cxx)
set(private_headers
  selfsimExactGeodesics.h
  selfsimSemanticDescriptor.h
  selfsimSemanticMetric.h
  selfsimSemanticSegments.h)

vtk_module_add_module(SelfSim::Semantic
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SelfSim::Semantic PRIVATE Eigen3::Eigen CGAL::CGAL OpenMP::OpenMP_CXX)
