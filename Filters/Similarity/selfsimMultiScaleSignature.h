// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimMultiScaleSignature.h
 * @brief A per-vertex multi-scale signature (ALGORITHMS.md §1, the multi-scale array
 * convention) with the exception map's bumps, evaluated at any scale (paper 000 §4).
 *
 * The signature is held once, divided by its median absolute deviation over all vertices and
 * scales (the "unit"), so every later quantity (objective, interval, offsets, scores) is in
 * MAD units and a mesh in millimetres and the same mesh in metres behave alike. Scales are
 * handled in the grid's own variable u (the value for `linear`, log t for `log`, log ℓ with
 * ℓ = (t/(1−t))^{1/4} for `log-length`), and S(x, u) is linear in u between samples.
 */
#ifndef selfsimMultiScaleSignature_h
#define selfsimMultiScaleSignature_h

#include "SelfSimSimilarityModule.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace selfsim
{
enum class ScaleKind
{
  Linear,
  Log,
  LogLength
};

/// `linear`, `log` or `log-length` (false when the name is none of them).
SELFSIMSIMILARITY_EXPORT bool ParseScaleKind(const std::string& name, ScaleKind& kind);
SELFSIMSIMILARITY_EXPORT std::string ScaleKindName(ScaleKind kind);
/// u = g(t), the grid's own variable, and its inverse.
SELFSIMSIMILARITY_EXPORT double GridVariable(ScaleKind kind, double scale);
SELFSIMSIMILARITY_EXPORT double ScaleFromGrid(ScaleKind kind, double u);

/// The C¹ impulse falloff of eq. 5: 1 − 3p² (p < 1/3), 1 − (−1.5p² + 3p − 0.5) (p < 1), else 0.
SELFSIMSIMILARITY_EXPORT double Falloff(double p);
/// Its derivative df/dp.
SELFSIMSIMILARITY_EXPORT double FalloffDerivative(double p);

/// One exception: S'(Vertex, u) += Offset · f(|u − Center| / Width) (MAD units, grid variable).
struct Bump
{
  int Vertex = 0;
  double Center = 0.0;
  double Offset = 0.0;
  double Width = 1.0;
};

/// The 64-bit FNV-1a hash of the values' bytes (doubles, column-major).
SELFSIMSIMILARITY_EXPORT std::uint64_t SignatureChecksum(const Eigen::MatrixXd& values);

class SELFSIMSIMILARITY_EXPORT MultiScaleSignature
{
public:
  /**
   * values: #V×a signature (a ≥ 2 scales), scales: a increasing scales (in the kind's domain:
   * positive for `log`, in (0, 1) for `log-length`). Returns an error message, empty on success;
   * on failure the object is unchanged.
   */
  std::string Set(const std::string& name, const Eigen::MatrixXd& values,
    const Eigen::VectorXd& scales, ScaleKind kind);

  const std::string& Name() const { return this->SignatureName; }
  int NumberOfVertices() const { return static_cast<int>(this->Normalized.rows()); }
  int NumberOfScales() const { return static_cast<int>(this->Normalized.cols()); }
  ScaleKind Kind() const { return this->GridKind; }
  const Eigen::VectorXd& Scales() const { return this->ScaleValues; }
  /// The scales in the grid variable u (increasing).
  const Eigen::VectorXd& Grid() const { return this->GridValues; }
  /// The median absolute deviation of the raw values (signature units per MAD unit).
  double Unit() const { return this->MAD; }
  std::uint64_t Checksum() const { return this->Hash; }
  /// The signature in MAD units, #V×a.
  const Eigen::MatrixXd& Values() const { return this->Normalized; }

  /// Replaces the bumps (kept sorted by vertex for the evaluations below).
  void SetBumps(std::vector<Bump> bumps);
  const std::vector<Bump>& Bumps() const { return this->BumpList; }

  /**
   * S'(x, u) for the given vertices (MAD units, bumps included), and dS'/du when derivatives
   * is not null. u is clamped to the grid.
   */
  void Sample(const std::vector<int>& vertices, double u, Eigen::VectorXd& values,
    Eigen::VectorXd* derivatives = nullptr) const;
  /// S'(x, u) for every vertex (MAD units, bumps included).
  void Column(double u, Eigen::VectorXd& values) const;
  /// S'(x, u_j) at the sample j for the given vertices (exact, no interpolation).
  void SampleAt(const std::vector<int>& vertices, int j, Eigen::VectorXd& values) const;

private:
  /// The segment [u_j, u_j+1] holding u and the weight of u_j+1.
  void Segment(double u, int& j, double& weight) const;
  double BumpSum(int vertex, double u, double* derivative) const;

  std::string SignatureName;
  Eigen::MatrixXd Normalized;
  Eigen::VectorXd ScaleValues;
  Eigen::VectorXd GridValues;
  ScaleKind GridKind = ScaleKind::Linear;
  double MAD = 1.0;
  std::uint64_t Hash = 0;
  std::vector<Bump> BumpList;
  /// BumpList[BumpStart[v] .. BumpStart[v + 1]) are vertex v's (empty when there are none).
  std::vector<int> BumpStart;
};
} // namespace selfsim

#endif
