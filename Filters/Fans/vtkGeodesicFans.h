// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkGeodesicFans
 * @brief Geodesic fans of every vertex: straightest-geodesic spokes with sampled signals, the
 * local descriptor that similarity-based editing compares.
 *
 * The method of Zelinka and Garland, "Similarity-based surface modelling using geodesic fans"
 * (SGP 2004), as Documentation/Algorithms.md §10 states it: at every vertex, NumberOfSpokes
 * straightest geodesics (Polthier and Schmies 1998) leave at equal angles of the vertex's
 * conformal tangent plane, spoke 0 along its first incident edge (connectivity only, so the
 * fans do not depend on the pose); each is sampled at SamplesPerSpoke points evenly in arc
 * length up to Extent; the Signals are read at the samples and normalised. This is the
 * expensive step: compute it once, then compare fans as often as needed (vtkFanSimilarityMap);
 * vtkFanSpokes draws one fan's spokes.
 *
 * Signals: a comma-separated list of `geometry` (each sample's offset from the centre in the
 * frame of its own spoke), point arrays of the input, and `Name@scale`, one scale of a
 * multi-scale signature (the convention of Algorithms.md §1.1: `Name` with the field array
 * `NameScales`; read between the bracketing scales as every SelfSim filter reads one), each
 * optionally with `:weight` (default 1), e.g. `geometry,Curvature:0.5,SSDS@0.4:2` (a point
 * array whose own name holds an '@' is read as it stands; names cannot hold ',' or ':'). An
 * array's components are normalised by their range over the mesh. `FanSignals` records each
 * signal as given, with its weight.
 *
 * Output: the input with
 * - point `FanValues` (float, S·R·d components; sample j of spoke s at (s·R + j)·d: the d
 *   normalised signal values, unitless, each in [0, weight/√k] for a signal of k components);
 * - point `FanMask` (unsigned char, S·R components): 1 where the sample lies on the surface, 0
 *   beyond a boundary (its values are 0 and no comparison reads them);
 * - point `FanPolarBase` (3 components): spoke 0's unit direction in the tangent plane;
 *   point `FanNormal` (3): the unit area-weighted normal (the geometry signal's, and the one the
 *   editing filters move along);
 * - field `FanSpokes`, `FanSamplesPerSpoke`, `FanDimension` (one int each), `FanExtent` (the
 *   spokes' arc length, mesh units), `FanSignals` (the signals with their weights, strings) and
 *   `NonManifoldFanVertices` (their count: their fans are all masked, as are those of points
 *   in no triangle).
 *
 * @warning Triangle meshes; faces are oriented consistently first (closed components outward)
 * for the counter-clockwise angles. A vertex whose faces do not form one fan (non-manifold) gets
 * an all-masked fan and a warning. Extent is a fraction of the bounding-box diagonal in the
 * mesh's principal axes, at most 0.5.
 *
 * @sa vtkFanSimilarityMap vtkFanSpokes vtkRingDescriptors
 */
#ifndef vtkGeodesicFans_h
#define vtkGeodesicFans_h

#include "SelfSimFansModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

class SELFSIMFANS_EXPORT vtkGeodesicFans : public vtkPolyDataAlgorithm
{
public:
  static vtkGeodesicFans* New();
  vtkTypeMacro(vtkGeodesicFans, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Spokes per fan. Default 12 (the paper used 10–25), range [3, 64].
  vtkSetClampMacro(NumberOfSpokes, int, 3, 64);
  vtkGetMacro(NumberOfSpokes, int);
  ///@}

  ///@{
  /// Samples per spoke. Default 8 (the paper used 5–15), range [1, 64].
  vtkSetClampMacro(SamplesPerSpoke, int, 1, 64);
  vtkGetMacro(SamplesPerSpoke, int);
  ///@}

  ///@{
  /// The spokes' arc length as a fraction of the bounding-box diagonal in the mesh's principal
  /// axes. Default 0.02 (the paper used 0.01–0.04), range [1e-4, 0.5].
  vtkSetClampMacro(Extent, double, 1e-4, 0.5);
  vtkGetMacro(Extent, double);
  ///@}

  ///@{
  /// The signals sampled on the fans (see above). Default "geometry".
  vtkSetStringMacro(Signals);
  vtkGetStringMacro(Signals);
  ///@}

protected:
  vtkGeodesicFans();
  ~vtkGeodesicFans() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfSpokes = 12;
  int SamplesPerSpoke = 8;
  double Extent = 0.02;
  char* Signals = nullptr;

private:
  vtkGeodesicFans(const vtkGeodesicFans&) = delete;
  void operator=(const vtkGeodesicFans&) = delete;

  /// The traced surface, kept while the input's points and cells stay the same (new signals or
  /// parameters then only sample again).
  struct Internals;
  std::unique_ptr<Internals> Cache;
};

#endif
