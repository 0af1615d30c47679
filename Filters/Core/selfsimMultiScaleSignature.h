// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimMultiScaleSignature.h
 * @brief The multi-scale signature convention of SelfSim (Documentation/Algorithms.md §1.1):
 * array names, scale kinds, the grid variable, and a per-vertex signature with the exception
 * map's bumps evaluated at any scale (Algorithms.md §5.4).
 *
 * A multi-scale signature `<Name>` is stored as three arrays: the point array `<Name>` (#V
 * tuples of a components, one per scale), the field array `<Name>Scales` (the a increasing
 * scales) and the field string array `<Name>ScaleKind` (`linear`, `log` or `log-length`: how
 * the scales are spaced, hence the variable interpolation is linear in). Producers write them
 * with selfsim::AttachMultiScaleArrays and consumers read them with
 * selfsim::GetMultiScaleArrays (SelfSim::Mesh, selfsimMultiScaleArrays.h).
 *
 * The signature is held once, divided by its median absolute deviation over all vertices and
 * scales (the "unit"), so every later quantity (objective, interval, offsets, scores) is in
 * MAD units and a mesh in millimetres and the same mesh in metres behave alike. Scales are
 * handled in the grid's own variable u (the value for `linear`, log t for `log`, log ℓ with
 * ℓ = (t/(1−t))^{1/4} for `log-length`), and S(x, u) is linear in u between samples.
 */
#ifndef selfsimMultiScaleSignature_h
#define selfsimMultiScaleSignature_h

#include "SelfSimCoreModule.h"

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

/// `<name>Scales`: the field array of a signature's scales.
SELFSIMCORE_EXPORT std::string ScalesArrayName(const std::string& name);
/// `<name>ScaleKind`: the field string array naming the scales' kind.
SELFSIMCORE_EXPORT std::string ScaleKindArrayName(const std::string& name);
/// `<name>AtSimilarityScale`: the perturbed signature at a similarity map's chosen scale.
SELFSIMCORE_EXPORT std::string AtSimilarityScaleArrayName(const std::string& name);

/// `linear`, `log` or `log-length` (false when the name is none of them).
SELFSIMCORE_EXPORT bool ParseScaleKind(const std::string& name, ScaleKind& kind);
SELFSIMCORE_EXPORT std::string ScaleKindName(ScaleKind kind);
/// u = g(t), the grid's own variable, and its inverse.
SELFSIMCORE_EXPORT double GridVariable(ScaleKind kind, double scale);
SELFSIMCORE_EXPORT double ScaleFromGrid(ScaleKind kind, double u);
/// The grid variable of every scale; "" when they are all finite and increasing, else why.
SELFSIMCORE_EXPORT std::string ScaleGrid(
  ScaleKind kind, const Eigen::VectorXd& scales, Eigen::VectorXd& grid);
/// The segment [grid_j, grid_j+1] (grid increasing, ≥ 2 values) holding u clamped to the grid,
/// and the weight of grid_j+1: a column at u is (1 − weight)·column_j + weight·column_j+1.
SELFSIMCORE_EXPORT void GridSegment(const Eigen::VectorXd& grid, double u, int& j, double& weight);

/// The C¹ impulse falloff of eq. 5: 1 − 3p² (p < 1/3), 1 − (−1.5p² + 3p − 0.5) (p < 1), else 0.
SELFSIMCORE_EXPORT double Falloff(double p);
/// Its derivative df/dp.
SELFSIMCORE_EXPORT double FalloffDerivative(double p);

/// One exception: S'(Vertex, u) += Offset · f(|u − Center| / Width) (MAD units, grid variable).
struct Bump
{
  int Vertex = 0;
  double Center = 0.0;
  double Offset = 0.0;
  double Width = 1.0;
};

/// The 64-bit FNV-1a hash of the values' bytes (doubles, column-major).
SELFSIMCORE_EXPORT std::uint64_t SignatureChecksum(const Eigen::MatrixXd& values);

class SELFSIMCORE_EXPORT MultiScaleSignature
{
public:
  /**
   * values: #V×a signature (a ≥ 2 scales), scales: a increasing scales (in the kind's domain:
   * positive for `log`, in (0, 1) for `log-length`). Throws selfsim::Error (the object
   * unchanged) when they cannot be a signature.
   */
  void Set(const std::string& name, const Eigen::MatrixXd& values, const Eigen::VectorXd& scales,
    ScaleKind kind);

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
