set(classes
  vtkFanSpokes
  vtkGeodesicFans)

set(private_sources
  selfsimFanArrays.cxx
  selfsimFanNeighbours.cxx
  selfsimFanQuantization.cxx
  selfsimFanSurface.cxx
  selfsimGeodesicFans.cxx
  selfsimStraightestGeodesics.cxx)
set(private_headers
  selfsimFanArrays.h
  selfsimFanNeighbours.h
  selfsimFanQuantization.h
  selfsimFanSurface.h
  selfsimGeodesicFans.h
  selfsimStraightestGeodesics.h)

vtk_module_add_module(SelfSim::Fans
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SelfSim::Fans PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
