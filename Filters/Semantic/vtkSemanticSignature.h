// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSemanticSignature
 * @brief The continuous semantic descriptor: every point's geodesic distance to each labeled
 * region of the mesh.
 *
 * The descriptor of Léon, Bonneel, Lavoué and Vandeborre, "Continuous semantic description of 3D
 * meshes" (Computers & Graphics 2016), as Documentation/Algorithms.md §11 states it: for every
 * label ℓ, round(10 + 100·area(ℓ)/area(mesh)) samples are drawn on ℓ's faces (by area, uniform
 * inside a face, seeded: the same samples on every run and platform), and d_ℓ(p) is the
 * geodesic distance from p to the nearest sample: by the heat method (Method Heat, the default:
 * one factorisation of the mesh, cached while its points and cells stay the same, one solve per
 * label; each sample enters as the corner of its face with its largest barycentric weight), or
 * exactly on the polyhedron (Method
 * Exact: CGAL's Surface_mesh_shortest_path, samples inside their faces; much slower, for
 * reference and small meshes; it needs a manifold surface). Sparse samples
 * keep the descriptor robust to segment boundaries drawn a little off: inside its own region
 * d_ℓ is small but not always 0.
 *
 * Input: a triangle mesh with a cell array of labels (LabelArrayName, default `SemanticLabel`:
 * integers, the index into the field string array `SemanticLabelNames`, −1 for an unlabeled
 * face), as vtkSemanticLabelReader attaches them. LabelSet fixes the descriptor's components
 * (a database's labels, so that meshes compare component by component); a label of the set
 * that the mesh does not have gets NaN: no distance, not "far".
 *
 * Output: the input with
 * - point `SemanticDistance` (double, one component per label of the set, each named after its
 *   label): d_ℓ, divided by √area(mesh) when NormalizeBySize is on (unitless; else mesh units);
 *   +∞ on a connected component that holds no sample of ℓ (and at points in no triangle); NaN
 *   for a label the mesh lacks;
 * - field `SemanticLabelSet` (strings: the components' labels in order), `SemanticSampleCount`
 *   (int per label of the set) and `SemanticNormalization` (double: the length d_ℓ was divided
 *   by, 1 without normalisation).
 *
 * @warning The label array must be a one-component cell array whose values are −1 or the index
 * of a name; names must be unique. A label the LabelSet leaves out is not described. A mesh
 * with an edge of more than two faces (non-manifold) is refused: geodesics are not defined
 * across it.
 *
 * @sa vtkSemanticLabelReader vtkHeatGeodesicDistance
 */
#ifndef vtkSemanticSignature_h
#define vtkSemanticSignature_h

#include "SelfSimSemanticModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <cstdint>
#include <memory>

class SELFSIMSEMANTIC_EXPORT vtkSemanticSignature : public vtkPolyDataAlgorithm
{
public:
  static vtkSemanticSignature* New();
  vtkTypeMacro(vtkSemanticSignature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The cell array of labels. Default "SemanticLabel".
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  ///@{
  /// The descriptor's labels in order, comma-separated (e.g. "head,torso,arm,leg"). Default
  /// empty: the input's own `SemanticLabelNames`, in their order.
  vtkSetStringMacro(LabelSet);
  vtkGetStringMacro(LabelSet);
  ///@}

  ///@{
  /// Divide the distances by √area(mesh), so that meshes of any size compare. Default on.
  vtkSetMacro(NormalizeBySize, bool);
  vtkGetMacro(NormalizeBySize, bool);
  vtkBooleanMacro(NormalizeBySize, bool);
  ///@}

  enum Methods
  {
    Heat = 0,
    Exact = 1
  };

  ///@{
  /// How distances are computed: Heat (default) or Exact (see above).
  vtkSetClampMacro(Method, int, Heat, Exact);
  vtkGetMacro(Method, int);
  void SetMethodToHeat() { this->SetMethod(Heat); }
  void SetMethodToExact() { this->SetMethod(Exact); }
  ///@}

  ///@{
  /// Run the heat method on the mesh's intrinsic Delaunay triangulation (the same surface and
  /// vertices, no negative cotangent weights; Algorithms.md §2.4). Default on: PSB-like meshes
  /// with slivers otherwise give distances far from the exact ones (Performance.md).
  vtkSetMacro(IntrinsicDelaunay, bool);
  vtkGetMacro(IntrinsicDelaunay, bool);
  vtkBooleanMacro(IntrinsicDelaunay, bool);
  ///@}

  ///@{
  /// The heat method's time as a multiple of the squared mean edge length. Default 0.25, range
  /// [0.01, 100]: on the intrinsic Delaunay triangulation a quarter of Crane et al.'s h² came
  /// closer to the exact distances on 18 of 19 PSB categories (median 2.3% against 6.5%;
  /// Performance.md); without it, keep 1.
  vtkSetClampMacro(HeatTimeFactor, double, 0.01, 100.0);
  vtkGetMacro(HeatTimeFactor, double);
  ///@}

  ///@{
  /// The seed of the samples. Default 0, any value (an unsigned int, as vtkSemanticLabeling's
  /// seed: ParaView's integer properties cannot carry 64-bit unsigned values).
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

protected:
  vtkSemanticSignature();
  ~vtkSemanticSignature() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* LabelArrayName = nullptr;
  char* LabelSet = nullptr;
  bool NormalizeBySize = true;
  unsigned int Seed = 0;
  int Method = Heat;
  double HeatTimeFactor = 0.25;
  bool IntrinsicDelaunay = true;

private:
  vtkSemanticSignature(const vtkSemanticSignature&) = delete;
  void operator=(const vtkSemanticSignature&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Cache;
};

#endif
