// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMinCutSegmentation
 * @brief   Segments a mesh into the parts a similarity map found, by a minimum cut.
 *
 * "Surfacing by Numbers" (Zelinka & Garland 2004) as Graus et al. 2021 use it, on the dual
 * graph (Algorithms.md §6): a node per input cell, an edge per interior mesh edge with
 * capacity e_ij = η(2π − θ_ij)/(2π) + γ·d_ij/d̄ (θ_ij the interior dihedral angle, π flat,
 * above π concave, so concave creases are cheap to cut; d_ij the edge length, d̄ the mean edge
 * length). Cells the similarity map classified similar (cell array `Similar`) or labeled
 * similar are tied to the source; cells labeled dissimilar (`SimilarityLabel` 2) to the sink;
 * every other cell whose signature lies outside the similarity interval gets a soft sink link
 * of OutsideWeight × its distance to the interval (minus the mean `SimilarityScore` of its
 * points) over the median of that distance among all such cells (so that the links do not
 * depend on how much the signature varies at the chosen scale, while the capacities are
 * about 1 per edge), so that there is a meaningful cut even without dissimilar labels, and the
 * cut is drawn towards cells far from the interval but may lie anywhere between the two sets,
 * where creases make it cheapest. "Infinite" links are the finite 1 + Σ capacities. The BK
 * maxflow (Boykov & Kolmogorov 2004, libmaxflow) solves the cut; the segments are the
 * connected components of the source side (smallest minimum cut), found breadth-first.
 * With SplitInstances (default) a component that holds several copies of the labeled part,
 * joined through a few similar cells, becomes one segment per copy: the cells deeper than
 * CoreFraction times the labeled part's depth form one core per copy, and each core is cut
 * from the other cores on the component's own graph (the cheapest closed cut, at a crease);
 * the joining cells no cut gives to a core become background.
 * Graus, Jacobson, Gingold, "Interacting with Self-Similarity", CAD 2021, §6.1.
 *
 * Input: one or more connections on port 0, each the output of a vtkSimilarityMap on the same
 * mesh (same points and cells): each is one *family* of segments (the paper's deer: legs and
 * antlers from two relation sets). The geometry is taken from the first connection. A cell
 * already in a segment of an earlier family stays there.
 *
 * Output arrays (port 0, the first input's structure and arrays passed through):
 * - `SegmentId` (cell, vtkIntArray, 1): segment index from 0, −1 for the background; numbered
 *   family by family, within a family in the order of each segment's lowest cell id.
 * - `SegmentId` (point, vtkIntArray, 1): the lowest segment id among the point's cells, −1 if
 *   none of its cells is in a segment.
 * - `SegmentFamily` (cell, vtkIntArray, 1): the input connection a cell's segment came from,
 *   −1 for the background.
 * - `SegmentCount` (field, vtkIntArray, 1): the number of segments.
 * - `SegmentCellCount` (field, vtkIntArray, one value per segment): cells in each segment.
 * - `CutCost` (field, vtkDoubleArray, one value per family): the minimum cut's capacity.
 * - `SplitSegments` (field, vtkIntArray, one value per family): connected pieces of the source
 *   side that held several copies and were split (0 with SplitInstances off).
 * Port 1: a vtkMultiBlockDataSet with one vtkPolyData per segment (its cells, its points and
 * their arrays; block name `Segment<i>`) when GenerateSegmentPieces is on, else empty.
 *
 * Faces are oriented consistently first (closed components outward, open ones by the volume
 * they sweep, as for the shape diameter), since convex and concave need outward normals.
 *
 * @warning Every family needs a cell classified similar (run vtkSimilarityMap first). Edges shared
 * by more than two faces join every pair of their cells with a flat dihedral. When every cell
 * is similar, each connected component is one segment (with a warning).
 *
 * @sa vtkSimilarityMap
 */
#ifndef vtkMinCutSegmentation_h
#define vtkMinCutSegmentation_h

#include "SelfSimSegmentationModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

class vtkMultiBlockDataSet;

class SELFSIMSEGMENTATION_EXPORT vtkMinCutSegmentation : public vtkPolyDataAlgorithm
{
public:
  static vtkMinCutSegmentation* New();
  vtkTypeMacro(vtkMinCutSegmentation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// η, the weight of the dihedral-angle term of the capacities. Default 1, range [0, 1e6].
  vtkSetClampMacro(DihedralWeight, double, 0.0, 1e6);
  vtkGetMacro(DihedralWeight, double);
  ///@}

  ///@{
  /// γ, the weight of the edge-length term of the capacities. Default 1, range [0, 1e6].
  vtkSetClampMacro(LengthWeight, double, 0.0, 1e6);
  vtkGetMacro(LengthWeight, double);
  ///@}

  ///@{
  /// The soft sink link of an unlabeled cell outside the similarity interval whose distance to
  /// the interval is the median of those cells' distances (the links are proportional to the
  /// distance); 0 leaves such cells free (then only dissimilar labels tie cells to the sink).
  /// Default 1, range [0, 1e6].
  vtkSetClampMacro(OutsideWeight, double, 0.0, 1e6);
  vtkGetMacro(OutsideWeight, double);
  ///@}

  ///@{
  /// The source link of a cell classified similar but not labeled: 0 ties it to the source
  /// (the paper's rule); a positive value is a soft link, so that small or thin similar
  /// patches bridging the parts can be cut off. Labeled similar cells are always tied.
  /// Default 0, range [0, 1e6].
  vtkSetClampMacro(SimilarWeight, double, 0.0, 1e6);
  vtkGetMacro(SimilarWeight, double);
  ///@}

  ///@{
  /// The cell array of the similarity classification (non-zero similar). Default `Similar`.
  vtkSetStringMacro(SimilarArrayName);
  vtkGetStringMacro(SimilarArrayName);
  ///@}

  ///@{
  /// The cell array of labels (0 none, 1 similar, 2 dissimilar); may be absent. Default
  /// `SimilarityLabel` (the labels vtkSimilarityMap used).
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  ///@{
  /// The point array of signed distances to the interval (positive inside, MAD units); needed
  /// when OutsideWeight > 0. Default `SimilarityScore`.
  vtkSetStringMacro(ScoreArrayName);
  vtkGetStringMacro(ScoreArrayName);
  ///@}

  ///@{
  /// One segment per similar part: a connected piece of the source side that holds several
  /// copies of the labeled part (joined through a few similar cells) is cut into one segment
  /// per copy (Documentation/Architecture.md, "Segmentation"). Default on.
  vtkSetMacro(SplitInstances, vtkTypeBool);
  vtkGetMacro(SplitInstances, vtkTypeBool);
  vtkBooleanMacro(SplitInstances, vtkTypeBool);
  ///@}

  ///@{
  /// With SplitInstances: a copy's core is where the surface distance to its segment's border
  /// is at least this fraction of the labeled part's depth (the largest such distance of a
  /// labeled cell). Default 0.4, range [0.05, 1].
  vtkSetClampMacro(CoreFraction, double, 0.05, 1.0);
  vtkGetMacro(CoreFraction, double);
  ///@}

  ///@{
  /// Also output every segment as its own polydata on port 1. Default off.
  vtkSetMacro(GenerateSegmentPieces, vtkTypeBool);
  vtkGetMacro(GenerateSegmentPieces, vtkTypeBool);
  vtkBooleanMacro(GenerateSegmentPieces, vtkTypeBool);
  ///@}

  /// The segment pieces (port 1).
  vtkMultiBlockDataSet* GetSegmentPieces();

protected:
  vtkMinCutSegmentation();
  ~vtkMinCutSegmentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double DihedralWeight = 1.0;
  double LengthWeight = 1.0;
  double OutsideWeight = 1.0;
  double SimilarWeight = 0.0;
  char* SimilarArrayName = nullptr;
  char* LabelArrayName = nullptr;
  char* ScoreArrayName = nullptr;
  vtkTypeBool GenerateSegmentPieces = false;
  vtkTypeBool SplitInstances = true;
  double CoreFraction = 0.4;

private:
  vtkMinCutSegmentation(const vtkMinCutSegmentation&) = delete;
  void operator=(const vtkMinCutSegmentation&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
