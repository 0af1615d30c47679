// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSimilarityModel.h
 * @brief The self-similarity model of paper 000 §4 (ALGORITHMS.md §4): labels, scale search,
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
#include "selfsimMultiScaleSignature.h"
#include "selfsimTriangleMesh.h"

#include <string>
#include <vector>

namespace selfsim
{
/// The objective when there are no dissimilar labels (ALGORITHMS.md §4, m = 0).
enum class NoDissimilarRule
{
  /// E = 1 + Σ_P |S(x) − S(y)| as printed (the flattest scale).
  Paper,
  /// Mean pairwise difference within P over the mean difference between P and the unlabeled
  /// vertices (a fixed stride sample of at most 4096 of them), each with a floor of 1e-3.
  Discriminative
};

/// Vertex labels: 0 unlabeled, 1 similar, 2 dissimilar.
enum VertexLabel : signed char
{
  Unlabeled = 0,
  SimilarLabel = 1,
  DissimilarLabel = 2
};

struct SimilarityOptions
{
  NoDissimilarRule Rule = NoDissimilarRule::Paper;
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
  /// of the interval (MAD units, positive inside).
  std::vector<unsigned char> Similar;
  Eigen::VectorXd Score;
  /// Dissimilar vertices pushed out (|Q|) and unlabeled vertices pushed with them.
  int PushedDissimilar = 0, PushedUnlabeled = 0;
  /// Seconds spent in each phase.
  double SearchSeconds = 0.0, RefineSeconds = 0.0, ExceptionSeconds = 0.0, ClassifySeconds = 0.0;
};

class SELFSIMSIMILARITY_EXPORT SimilarityModel
{
public:
  /// Sets the signature (see MultiScaleSignature::Set); forgets committed sets. "" on success.
  std::string SetSignature(const std::string& name, const Eigen::MatrixXd& values,
    const Eigen::VectorXd& scales, ScaleKind kind);
  const MultiScaleSignature& Signature() const { return this->Perturbed; }
  bool HasSignature() const { return this->Perturbed.NumberOfScales() >= 2; }

  /**
   * Face labels (0 none, 1 similar, 2 dissimilar; one per face of F) to vertex labels. A
   * vertex of both a similar and a dissimilar face becomes unlabeled and is counted in
   * conflicts. Returns an error for labels out of range or of the wrong count.
   */
  static std::string VertexLabels(const FaceMatrix& F, int numberOfVertices,
    const std::vector<int>& faceLabels, std::vector<signed char>& vertexLabels, int& conflicts);

  /// One labelling: scale search, interval, exceptions, classification. "" on success.
  std::string Evaluate(const std::vector<signed char>& vertexLabels,
    const SimilarityOptions& options, SimilarityResult& result) const;

  /// Remembers a relation set; later evaluations see its bumps.
  void Commit(const RelationSet& set);
  const std::vector<RelationSet>& Committed() const { return this->Sets; }
  void ClearCommitted();

  /**
   * Writes the model (signature identity, the face labels given, committed sets) as versioned
   * JSON, atomically (temporary file + rename). "" on success.
   */
  std::string Save(const std::string& path, const std::vector<int>& faceLabels) const;
  /**
   * Reads a model written by Save for this signature and numberOfFaces faces, validating
   * everything first; on any error the model and faceLabels are unchanged.
   */
  std::string Load(const std::string& path, int numberOfFaces, std::vector<int>& faceLabels);

  /// The format version Save writes (and the newest Load reads).
  static constexpr int FormatVersion = 1;

private:
  void ApplyCommittedBumps();

  MultiScaleSignature Perturbed;
  std::vector<RelationSet> Sets;
};
} // namespace selfsim

#endif
