// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSimilarityMap
 * @brief   Classifies every vertex as similar or not to a few labeled regions (Algorithms.md §5).
 *
 * The user labels faces similar or dissimilar; the filter finds the scale t_s of a multi-scale
 * signature that best separates them (E_scale of Algorithms.md §5.2–5.3 on the signature divided by
 * its median absolute deviation, coarse over the samples then L-BFGS-B), takes the interval of
 * the similar values at t_s, pushes dissimilar values out of it with the exception map (C¹
 * impulse falloff of eq. 5 across scales), and marks every vertex whose perturbed value lies in
 * the interval (Documentation/Algorithms.md §5). Graus, Jacobson, Gingold, "Interacting with
 * Self-Similarity", CAD 2021, §4. The default Method classifies over the whole signature instead
 * of at t_s alone (see SetMethod, Algorithms.md §5.6).
 *
 * The filter holds no labels and no history: what the user has said lives in its Model (a
 * vtkSimilarityModel: regions over the label array, committed relation sets, its file), a
 * parameter like any other. An update hands its relation set to the model, which can then
 * commit it; later updates see the committed sets' exceptions.
 *
 * Input: a triangle mesh (polygons and strips are triangulated; labels stay per input cell)
 * with a multi-scale point array (Algorithms.md §1.1: `<Name>`, field `<Name>Scales`, field
 * string `<Name>ScaleKind`; SSDS, HKS, WKS or any array following it) and, optionally, a cell
 * array of labels (`Label` by default: 0 none, 1 similar, 2 dissimilar). The model's regions
 * override the array's labels. Changing labels re-runs only this cheap step: the model reads
 * the signature once (keyed on the arrays' MTime).
 *
 * Output arrays (the input's arrays are passed through):
 * - `Similar` (point, vtkUnsignedCharArray, 1 component): 1 similar, 0 not; labeled vertices
 *   keep their label.
 * - `SimilarityScore` (point, vtkDoubleArray, 1): signed distance of S'(x, t_s) to the nearer
 *   end of the interval in MAD units (positive inside the interval); with the multi-scale
 *   method the ⌈ScaleFraction·m⌉-th largest signed distance to the widened intervals of m ≈ 25
 *   evenly spaced samples, with the sign of the classification (≥ 0 exactly where similar).
 * - `<Name>AtSimilarityScale` (point, vtkDoubleArray, 1), e.g. `SSDSAtSimilarityScale`: the
 *   perturbed signature S'(x, t_s) in signature units (committed and current exceptions
 *   included); vtkCurvePropagation compares curves on it.
 * - `Similar` (cell, vtkUnsignedCharArray, 1): labeled cells keep their label (1 similar, 0
 *   dissimilar); any other cell is 1 when each of its vertices is similar or labeled
 *   dissimilar and at least one is similar (a dissimilar stroke next to a part does not take
 *   the part's rim with it).
 * - `SimilarityLabel` (cell, vtkUnsignedCharArray, 1): the labels this update used (0 none,
 *   1 similar, 2 dissimilar): the label array with the model's regions applied.
 * - `SimilarityScale` (field, vtkDoubleArray, 1): t_s in the signature's scale parameter.
 * - `SimilarityInterval` (field, vtkDoubleArray, 2): [I_min, I_max] in signature units.
 * - `ScaleObjective` (field, vtkDoubleArray, one value per scale sample): E_scale at each
 *   sample of `<Name>Scales` (Figure 4).
 * - `SimilarityConflicts` (field, vtkIntArray, 1): vertices shared by a similar and a
 *   dissimilar face (left unlabeled by the paper's method, similar by the multi-scale one).
 * - `SimilarityExceptions` (field, vtkIntArray, 2): dissimilar and unlabeled vertices pushed
 *   out of the interval at t_s by this labeling's exception map (the paper's classification
 *   uses it; the multi-scale one does not, but a committed set keeps these bumps, so later
 *   queries of either method see them).
 * - `SimilarityCommittedSets` (field, vtkIntArray, 1): the committed relation sets this update
 *   saw.
 *
 * @warning The signature needs at least 2 scales; there must be at least one similar label
 * and at least one unlabeled vertex. A vertex of both a similar and a dissimilar face becomes
 * unlabeled with the paper's method and similar with the multi-scale one (counted in
 * `SimilarityConflicts`), which is not an error.
 *
 * @sa vtkSimilarityModel vtkSimilaritySession vtkSmoothShapeDiameterSignature
 * vtkHeatKernelSignature vtkWaveKernelSignature
 */
#ifndef vtkSimilarityMap_h
#define vtkSimilarityMap_h

#include "SelfSimSimilarityModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <vtkSmartPointer.h>

class vtkSimilarityModel;

class SELFSIMSIMILARITY_EXPORT vtkSimilarityMap : public vtkPolyDataAlgorithm
{
public:
  static vtkSimilarityMap* New();
  vtkTypeMacro(vtkSimilarityMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The signature point array. Default none: the first point array that has a
  /// `<Name>Scales` field array.
  vtkSetStringMacro(SignatureArrayName);
  vtkGetStringMacro(SignatureArrayName);
  ///@}

  ///@{
  /// The cell array of labels (0 none, 1 similar, 2 dissimilar); absent is allowed when the
  /// model has regions. Default `Label`.
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  enum
  {
    PaperRule = 0,
    DiscriminativeRule = 1
  };
  ///@{
  /// The objective when there are no dissimilar labels (Algorithms.md §5.3): 0 the paper's
  /// (the flattest scale), 1 discriminative (within-P over P-to-unlabeled differences).
  /// Default 0 (chosen by measurement, see Documentation/Architecture.md).
  vtkSetClampMacro(NoDissimilarRule, int, PaperRule, DiscriminativeRule);
  vtkGetMacro(NoDissimilarRule, int);
  void SetNoDissimilarRuleToPaper() { this->SetNoDissimilarRule(PaperRule); }
  void SetNoDissimilarRuleToDiscriminative() { this->SetNoDissimilarRule(DiscriminativeRule); }
  ///@}

  enum
  {
    PaperMethod = 0,
    MultiScaleMethod = 1
  };
  ///@{
  /// How vertices are classified: 0 the paper's (inside the similar interval at the one scale
  /// t_s, dissimilar labels pushed out by the exception map), 1 over the whole signature
  /// (inside each scale sample's interval of the similar vertices, widened by IntervalMargin,
  /// at no fewer than ScaleFraction of the samples; dissimilar labels remove their own cells and
  /// the vertices whose curves are much nearer to theirs, see DissimilarReach, and never move
  /// the rest of the map). Default 1, chosen on the PSB
  /// workflow benchmark (Documentation/Performance.md). With 1, t_s (for the outputs at the
  /// similarity scale and the exception map) uses the discriminative objective when there are
  /// no dissimilar labels, whatever NoDissimilarRule says.
  vtkSetClampMacro(Method, int, PaperMethod, MultiScaleMethod);
  vtkGetMacro(Method, int);
  void SetMethodToPaper() { this->SetMethod(PaperMethod); }
  void SetMethodToMultiScale() { this->SetMethod(MultiScaleMethod); }
  ///@}

  ///@{
  /// Method 1: the fraction of scale samples at which a similar vertex lies inside the
  /// interval. Default 0.5, range [0.01, 1].
  vtkSetClampMacro(ScaleFraction, double, 0.01, 1.0);
  vtkGetMacro(ScaleFraction, double);
  ///@}

  ///@{
  /// Method 1: each sample's interval grows by this fraction of its width on both sides (an
  /// interval of zero width by this fraction of one MAD unit, Algorithms.md §5.6).
  /// Default 0.1, range [0, 10].
  vtkSetClampMacro(IntervalMargin, double, 0.0, 10.0);
  vtkGetMacro(IntervalMargin, double);
  ///@}

  ///@{
  /// Method 1: each sample's interval runs from this quantile of the similar vertices' values
  /// to one minus it (before the margin), so that a few extreme labeled vertices do not widen
  /// it; 0 is [min, max]. Default 0, range [0, 0.25]. On the PSB workflow benchmark 0.05 lifts
  /// the first query on Teddy from 0.50 to 0.66 but lowers it on Human from 0.88 to 0.74
  /// (Documentation/Architecture.md).
  vtkSetClampMacro(IntervalQuantile, double, 0.0, 0.25);
  vtkGetMacro(IntervalQuantile, double);
  ///@}

  ///@{
  /// Method 1: an unlabeled vertex is not similar when its signature curve (over the scales) is
  /// nearer to a dissimilar vertex's than DissimilarReach times its distance to the nearest
  /// similar vertex's, so one dissimilar stroke removes the copies of what it covers; 0 lets a
  /// dissimilar label remove only its own cells. Default 0.25, range [0, 1].
  vtkSetClampMacro(DissimilarReach, double, 0.0, 1.0);
  vtkGetMacro(DissimilarReach, double);
  ///@}

  ///@{
  /// Refine the best scale sample with L-BFGS-B. Default on.
  vtkSetMacro(RefineScale, vtkTypeBool);
  vtkGetMacro(RefineScale, vtkTypeBool);
  vtkBooleanMacro(RefineScale, vtkTypeBool);
  ///@}

  ///@{
  /// The labels and committed relation sets the map uses (see vtkSimilarityModel). Default: a
  /// model of its own, empty. Several maps may share one model; setting null restores an empty
  /// model of its own.
  void SetModel(vtkSimilarityModel* model);
  vtkSimilarityModel* GetModel();
  ///@}

  /// Includes the model's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkSimilarityMap();
  ~vtkSimilarityMap() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* SignatureArrayName = nullptr;
  char* LabelArrayName = nullptr;
  int NoDissimilarRule = PaperRule;
  int Method = MultiScaleMethod;
  double ScaleFraction = 0.5;
  double IntervalMargin = 0.1;
  double IntervalQuantile = 0.0;
  double DissimilarReach = 0.25;
  vtkTypeBool RefineScale = true;

  vtkSmartPointer<vtkSimilarityModel> Model;

private:
  vtkSimilarityMap(const vtkSimilarityMap&) = delete;
  void operator=(const vtkSimilarityMap&) = delete;
};

#endif
