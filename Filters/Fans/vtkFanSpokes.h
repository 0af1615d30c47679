// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkFanSpokes
 * @brief The spokes of one vertex's geodesic fan as polylines on the surface, with its samples,
 * to show what a fan compares.
 *
 * Traces again, on the input's surface, the straightest-geodesic spokes of the fan of Vertex
 * exactly as vtkGeodesicFans computed them (Documentation/Algorithms.md §10.2–10.3): the number
 * of spokes, samples per spoke and extent come from the input's field arrays `FanSpokes`,
 * `FanSamplesPerSpoke` and `FanExtent`, so the input is a vtkGeodesicFans output (or anything
 * that passed its field data on, such as vtkFanSimilarityMap's). A cheap filter: the traced
 * surface is cached on the input's points and cells, so changing Vertex traces only the fan.
 *
 * Output (a new polydata, not the mesh):
 * - one polyline per spoke that leaves the vertex, through every edge it crosses and every
 *   vertex it passes, to its last sample or to where it stopped (a boundary); one vertex cell per
 *   sample reached;
 * - point `ArcLength` (double, mesh units): the distance along the spoke from the centre;
 *   point `FanSample` (unsigned char): 1 at a sample, 0 at a crossing;
 * - cell `SpokeId` (int, 0..S−1, spoke 0 along the polar base, counter-clockwise seen from
 *   outside) for lines and vertex cells alike;
 * - field `FanSpokeVertex` (vtkIdType): the vertex.
 *
 * @warning Vertex must be a point of the input. A vertex whose faces do not form one fan, or in
 * no triangle, has no spokes: the output is empty, with a warning.
 *
 * @sa vtkGeodesicFans vtkFanSimilarityMap
 */
#ifndef vtkFanSpokes_h
#define vtkFanSpokes_h

#include "SelfSimFansModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

class SELFSIMFANS_EXPORT vtkFanSpokes : public vtkPolyDataAlgorithm
{
public:
  static vtkFanSpokes* New();
  vtkTypeMacro(vtkFanSpokes, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The point id of the fan's centre. Default 0, range [0, VTK_ID_MAX].
  vtkSetClampMacro(Vertex, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(Vertex, vtkIdType);
  ///@}

protected:
  vtkFanSpokes();
  ~vtkFanSpokes() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType Vertex = 0;

private:
  vtkFanSpokes(const vtkFanSpokes&) = delete;
  void operator=(const vtkFanSpokes&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Cache;
};

#endif
