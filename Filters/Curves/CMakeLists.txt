# Surface curves (paper 000 §5). vtkCurvePropagation and vtkCurveGeometryTransfer come with the
# rest of issue 8; the kernel is built and tested first.
set(classes)

set(private_sources
  selfsimCurvePropagation.cxx
  selfsimSurfaceCurve.cxx)
set(private_headers
  selfsimCurvePropagation.h
  selfsimSurfaceCurve.h)

vtk_module_add_module(SelfSim::Curves
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
# LBFGSpp (Debian liblbfgspp-dev) is header-only, in /usr/include.
vtk_module_link(SelfSim::Curves PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
