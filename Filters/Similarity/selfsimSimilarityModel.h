// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSimilarityModel.h
 * @brief The self-similarity model of Graus et al. 2021 (Algorithms.md §5): labels, scale search,
 * interval, exception map, classification, committed relation sets, persistence.
 *
 * Everything is in MAD units of the signature (see selfsimMultiScaleSignature.h) and in the
 * grid variable u of its scales. One relation set is the similar vertices P (n ≥ 1) and the
 * dissimilar vertices N (m ≥ 0). Evaluate() runs the cheap part for one labelling (the
 * signature is never recomputed); Commit() remembers the result's scale, interval and bumps,
 * and every later evaluation sees the perturbed signature S' = S + Σ bumps.
 */
#ifndef selfsimSimilarityModel_h
#define selfsimSimilarityModel_h

#include "SelfSimSimilarityModule.h"
#include "selfsimLabels.h"
#include "selfsimMultiScaleSignature.h"
#include "selfsimTriangleMesh.h"

#include <string>
#include <vector>

namespace selfsim
{
/// The objective when there are no dissimilar labels (Algorithms.md §5.3, m = 0).
enum class NoDissimilarRule
{
  /// E = 1 + Σ_P |S(x) − S(y)| as printed (the flattest scale).
  Paper,
  /// Mean pairwise difference within P over the mean difference between P and the unlabeled
  /// vertices (a fixed stride sample of at most 4096 of them), each with a floor of 1e-3.
  Discriminative
};

/// How vertices are classified once the labels are known (Documentation/Architecture.md).
enum class ClassificationMethod
{
  /// The paper's: S'(x, t_s) inside the similar vertices' interval at the one chosen scale.
  Paper,
  /// Over the whole signature: S'(x, u_j) inside the similar vertices' interval at sample j,
  /// widened by IntervalMargin of its width, at no fewer than ScaleFraction of the samples.
  /// Dissimilar labels remove only their own vertices, so a correction never moves the map.
  MultiScale
};

struct SimilarityOptions
{
  NoDissimilarRule Rule = NoDissimilarRule::Paper;
  ClassificationMethod Method = ClassificationMethod::Paper;
  /// MultiScale: the fraction of scale samples a similar vertex is inside at, in (0, 1].
  double ScaleFraction = 0.5;
  /// MultiScale: each sample's interval grows by this fraction of its width on both sides.
  double IntervalMargin = 0.1;
  /// MultiScale: each sample's interval runs from this quantile of the similar values to one
  /// minus it, in [0, 0.25); 0 is [min, max].
  double IntervalQuantile = 0.0;
  /// MultiScale: an unlabeled vertex is not similar when its signature curve is nearer to a
  /// dissimilar vertex's than DissimilarReach times its distance to the nearest similar
  /// vertex's (root mean square over scales); 0 lets dissimilar labels remove only themselves.
  double DissimilarReach = 0.25;
  /// L-BFGS-B refinement of the best coarse sample (the paper does it; its code does not).
  bool Refine = true;
  int MaximumRefinementIterations = 50;
};

/// One relation set as committed: its scale, interval and exceptions.
struct RelationSet
{
  double GridScale = 0.0;                      // u_s
  double Scale = 0.0;                          // t_s, the paper's scale parameter
  double IntervalMin = 0.0, IntervalMax = 0.0; // MAD units
  std::vector<int> Similar, Dissimilar;        // vertices
  std::vector<Bump> Bumps;
};

struct SimilarityResult
{
  RelationSet Set;
  /// E at every scale sample (the coarse search), and at the chosen scale.
  Eigen::VectorXd Objective;
  double CoarseObjective = 0.0, ChosenObjective = 0.0;
  /// Per vertex: 1 similar, 0 not; and the signed distance of S'(x, t_s) to the nearer end
  /// of the interval (MAD units, positive inside). MultiScale: the ⌈ScaleFraction·m⌉-th
  /// largest signed distance to the widened intervals of m ≈ 25 evenly spaced samples, its
  /// sign set by the classification (≥ 0 exactly for the vertices classified similar).
  std::vector<unsigned char> Similar;
  Eigen::VectorXd Score;
  /// S'(x, t_s) of every vertex with the committed sets' and this set's exceptions (MAD units).
  Eigen::VectorXd AtScale;
  /// Dissimilar vertices pushed out (|Q|) and unlabeled vertices pushed with them.
  int PushedDissimilar = 0, PushedUnlabeled = 0;
  /// Seconds spent in each phase.
  double SearchSeconds = 0.0, RefineSeconds = 0.0, ExceptionSeconds = 0.0, ClassifySeconds = 0.0;
};

class SELFSIMSIMILARITY_EXPORT SimilarityModel
{
public:
  /// Sets the signature (see MultiScaleSignature::Set); forgets committed sets. Throws
  /// selfsim::Error (nothing changed) when it cannot be a signature.
  void SetSignature(const std::string& name, const Eigen::MatrixXd& values,
    const Eigen::VectorXd& scales, ScaleKind kind);
  const MultiScaleSignature& Signature() const { return this->Perturbed; }
  bool HasSignature() const { return this->Perturbed.NumberOfScales() >= 2; }

  /**
   * Face labels (0 none, 1 similar, 2 dissimilar; one per face of F) to vertex labels. A
   * vertex of both a similar and a dissimilar face is counted in conflicts and becomes
   * unlabeled, or similar with similarWins (the similar part's rim belongs to its range).
   * Throws selfsim::Error for labels out of range or of the wrong count.
   */
  static void VertexLabels(const FaceMatrix& F, int numberOfVertices,
    const std::vector<int>& faceLabels, std::vector<signed char>& vertexLabels, int& conflicts,
    bool similarWins = false);

  /// One labelling: scale search, interval, exceptions, classification. Throws selfsim::Error
  /// (with what to change) when the labels or options cannot give a map.
  void Evaluate(const std::vector<signed char>& vertexLabels, const SimilarityOptions& options,
    SimilarityResult& result) const;

  /// Remembers a relation set; later evaluations see its bumps.
  void Commit(const RelationSet& set);
  const std::vector<RelationSet>& Committed() const { return this->Sets; }
  void ClearCommitted();

  /**
   * Writes the model (signature identity, the face labels given, committed sets) as versioned
   * JSON, atomically (temporary file + rename). Throws selfsim::Error when it cannot.
   */
  void Save(const std::string& path, const std::vector<int>& faceLabels) const;
  /**
   * Reads a model written by Save for this signature and numberOfFaces faces, validating
   * everything first; on any error (selfsim::Error) the model and faceLabels are unchanged.
   */
  void Load(const std::string& path, int numberOfFaces, std::vector<int>& faceLabels);

  /// The format version Save writes (and the newest Load reads).
  static constexpr int FormatVersion = 1;

private:
  void ApplyCommittedBumps();
  // The phases of Evaluate (Documentation/Algorithms.md §5.3–5.6), on the labeled vertices.
  /// The scale search: the coarse objective over the samples, then L-BFGS-B; returns u_s.
  double SearchScale(const std::vector<int>& similar, const std::vector<int>& dissimilar,
    const std::vector<int>& unlabeled, const SimilarityOptions& options,
    SimilarityResult& result) const;
  /// The interval at u_s, this set's exception map and S'(x, t_s) (result.Set, AtScale).
  void IntervalAndExceptions(const std::vector<int>& similar, const std::vector<int>& dissimilar,
    const std::vector<int>& unlabeled, double chosen, SimilarityResult& result) const;
  /// ClassificationMethod::Paper: Similar and Score from S'(x, t_s) and the interval.
  static void ClassifyAtScale(
    const std::vector<signed char>& vertexLabels, SimilarityResult& result);
  /// ClassificationMethod::MultiScale: Similar and Score of result from every sample.
  void ClassifyOverScales(const std::vector<signed char>& vertexLabels,
    const std::vector<int>& similar, const SimilarityOptions& options,
    SimilarityResult& result) const;
  /// Unlabeled similar vertices whose curve is much nearer a dissimilar one become not similar.
  void RemoveNearDissimilar(const std::vector<signed char>& vertexLabels,
    const std::vector<int>& similar, double reach, SimilarityResult& result) const;

  MultiScaleSignature Perturbed;
  std::vector<RelationSet> Sets;
};
} // namespace selfsim

#endif
