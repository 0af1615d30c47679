# SPDX-License-Identifier: GPL-3.0-or-later
# The libraries SelfSim's modules use besides VTK: shared by the main build and the ParaView
# plugin's build (cmake/SelfSimParaView.cmake).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Found here so that every module sees the same dependencies: Spectra (eigenpairs for the
# spectral signatures) and the BK maxflow library (segmentation), which has no CMake package.
find_package(Spectra 1.0 REQUIRED)
# Similarity models are saved as JSON; the command line parses with CLI11.
find_package(nlohmann_json 3 REQUIRED)
# The fan kd-tree (header-only nanoflann, Debian's libnanoflann-dev).
find_path(SELFSIM_NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
# Exact polyhedral geodesics for the semantic descriptor (header-only CGAL 5.5, GPL).
find_package(CGAL 5.5 REQUIRED)
# The semantic labeling's classifier (XGBoost's C API, Debian's libxgboost-dev, Apache-2.0).
# Not find_package(xgboost): Debian 12's XGBoost CMake package also declares the xgboost command
# line tool, which is in another package (xgboost), and fails when that is not installed.
find_path(SELFSIM_XGBOOST_INCLUDE_DIR xgboost/c_api.h REQUIRED)
find_library(SELFSIM_XGBOOST_LIBRARY xgboost REQUIRED)
add_library(xgboost::xgboost UNKNOWN IMPORTED)
set_target_properties(xgboost::xgboost PROPERTIES IMPORTED_LOCATION "${SELFSIM_XGBOOST_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${SELFSIM_XGBOOST_INCLUDE_DIR}")
# CHOLMOD (SuiteSparse 5.12, no CMake file in Debian 12) factorises the SSDS anchors; its
# supernodal kernels call BLAS, which Debian's libopenblas0-openmp provides (the reference BLAS
# would halve the gain). The BLAS in use is update-alternatives' choice for libblas.so.3: with
# libopenblas0-pthread also installed it may be that one, which threads inside each OpenMP window
# of the SSDS solver (the timings in Performance.md are the OpenMP build's).
find_path(SELFSIM_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(SELFSIM_CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(selfsim::cholmod UNKNOWN IMPORTED)
set_target_properties(selfsim::cholmod PROPERTIES IMPORTED_LOCATION "${SELFSIM_CHOLMOD_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${SELFSIM_CHOLMOD_INCLUDE_DIR}")
# GIfTI through the reference gifticlib (Debian's libgiftiio-dev: no CMake or pkg-config file).
# Its header (no extern "C") includes nifti1_io.h (libniftiio-dev, which it pulls in), zlib.h
# and expat.h.
find_path(SELFSIM_GIFTI_INCLUDE_DIR gifti_io.h PATH_SUFFIXES gifti REQUIRED)
find_path(SELFSIM_NIFTI_INCLUDE_DIR nifti1_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(SELFSIM_GIFTI_LIBRARY giftiio REQUIRED)
find_package(ZLIB REQUIRED)
# expat also for SelfSim's own check of a file's element structure before gifticlib parses it.
find_package(EXPAT REQUIRED)
add_library(selfsim::gifti UNKNOWN IMPORTED)
set_target_properties(selfsim::gifti PROPERTIES IMPORTED_LOCATION "${SELFSIM_GIFTI_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${SELFSIM_GIFTI_INCLUDE_DIR};${SELFSIM_NIFTI_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "ZLIB::ZLIB;EXPAT::EXPAT")
find_package(PkgConfig REQUIRED)
pkg_check_modules(MAXFLOW REQUIRED IMPORTED_TARGET maxflow)
