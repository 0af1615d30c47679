set(classes
  vtkHeatKernelSignature
  vtkLaplaceBeltramiEigenpairs
  vtkShapeDiameterFunction
  vtkSmoothShapeDiameterSignature
  vtkSpectralSignature
  vtkWaveKernelSignature)

set(private_sources
  selfsimLaplaceBeltrami.cxx
  selfsimShapeDiameter.cxx
  selfsimSignatureArrays.cxx
  selfsimSmoothShapeDiameter.cxx
  selfsimSpectralSignatures.cxx)
set(private_headers
  selfsimLaplaceBeltrami.h
  selfsimShapeDiameter.h
  selfsimSignatureArrays.h
  selfsimSmoothShapeDiameter.h
  selfsimSpectralSignatures.h)

vtk_module_add_module(SelfSim::Signatures
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SelfSim::Signatures PRIVATE Eigen3::Eigen Spectra::Spectra OpenMP::OpenMP_CXX
  selfsim::cholmod)
