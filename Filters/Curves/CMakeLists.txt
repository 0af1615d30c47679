# Surface curves (Documentation/Algorithms.md §7).
set(classes
  vtkCurveGeometryTransfer
  vtkCurveImprint
  vtkCurvePropagation
  vtkSurfaceCurveReader
  vtkSurfaceCurveWriter)

set(private_sources
  selfsimCurvePolyData.cxx
  selfsimCurvePropagation.cxx
  selfsimSurfaceCurve.cxx)
set(private_headers
  selfsimCurvePolyData.h
  selfsimCurvePropagation.h
  selfsimSurfaceCurve.h)

vtk_module_add_module(SelfSim::Curves
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
# LBFGSpp (Debian liblbfgspp-dev) is header-only, in /usr/include.
vtk_module_link(SelfSim::Curves PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
