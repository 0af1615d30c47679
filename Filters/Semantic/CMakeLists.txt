set(classes
  vtkSemanticClassifier
  vtkSemanticCorrespondence
  vtkSemanticDistanceMap
  vtkSemanticLabeling
  vtkSemanticLabelReader
  vtkSemanticSignature
  vtkSemanticWeight)

set(private_sources
  selfsimExactGeodesics.cxx
  selfsimSemanticClassifier.cxx
  selfsimSemanticDescriptor.cxx
  selfsimSemanticLabeling.cxx
  selfsimSemanticMeshProblem.cxx
  selfsimSemanticMetric.cxx
  selfsimSemanticSegments.cxx)
set(private_headers
  selfsimExactGeodesics.h
  selfsimSemanticClassifier.h
  selfsimSemanticDescriptor.h
  selfsimSemanticLabeling.h
  selfsimSemanticMeshProblem.h
  vtkSemanticClassifierInternals.h
  selfsimSemanticMetric.h
  selfsimSemanticSegments.h
  selfsimSplitMix64.h)

vtk_module_add_module(SelfSim::Semantic
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SelfSim::Semantic PRIVATE Eigen3::Eigen CGAL::CGAL nlohmann_json::nlohmann_json
  xgboost::xgboost OpenMP::OpenMP_CXX)
