# Interactor widgets (Documentation/Algorithms.md §5.1 scenarios A and B, §5, §7, §9).
set(classes
  vtkLabelBrushRepresentation
  vtkLabelBrushWidget
  vtkSurfaceCurveRepresentation
  vtkSurfaceCurveWidget)

set(private_sources
  selfsimSurfacePicker.cxx)
set(private_headers
  selfsimSurfacePicker.h)

vtk_module_add_module(SelfSim::Widgets
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
