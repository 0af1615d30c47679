// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimGeodesicFans.h
 * @brief Geodesic fans of every vertex, their signals and their comparison by spoke rotation
 * (Documentation/Algorithms.md §10; Zelinka & Garland, "Similarity-based surface modelling using
 * geodesic fans", SGP 2004).
 *
 * No VTK inside. A fan at vertex p has S spokes, straightest geodesics leaving p at the conformal
 * angles 2πs/S (s = 0..S−1, spoke 0 along p's polar base), each sampled at R points at the arc
 * lengths r·(j+1)/R (j = 0..R−1), r the extent. A sample beyond the mesh boundary is
 * unavailable (its mask is 0) and takes part in no comparison.
 *
 * Signals are sampled at each sample point and concatenated into d values per sample:
 * - geometry (ω_geom): the sample's offset from p in the frame of its own spoke, (t_s, b_s, n)
 *   with n p's unit area-weighted normal, t_s the spoke's start direction projected into the
 *   plane ⊥ n and b_s = t_s × n, so that shifting spokes is a rotation of the fan;
 * - any per-vertex array of k components, interpolated with the barycentric weights.
 * Every component is normalised to [0, 1/√k] (geometry: by its largest possible size, the
 * extent; an array: by its range over the mesh) and multiplied by the signal's weight, so that
 * a sample's largest difference is the weight.
 *
 * D(p, q) = min over shifts k of D_k, D_k = Σ over spokes s and samples j available in both of
 * ‖ω_p(s, j) − ω_q(s + k mod S, j)‖², scaled by S·R / (number of such samples) so that fans cut
 * by a boundary compare on the same scale (∞ when they share none). The best k says that p's
 * polar base matches q's spoke k; the continuous rotation refines it between spokes by the
 * vertex of the parabola through D_{k−1}, D_k, D_{k+1}.
 */
#ifndef selfsimGeodesicFans_h
#define selfsimGeodesicFans_h

#include "SelfSimFansModule.h"
#include "selfsimStraightestGeodesics.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace selfsim
{
struct FanOptions
{
  int Spokes = 12;
  int Samples = 8;
  /// The arc length of every spoke (mesh units, > 0).
  double Extent = 0.0;
};

/// One signal sampled on the fans: geometry, or a per-vertex array (#V×k).
struct FanSignal
{
  bool Geometry = false;
  Eigen::MatrixXd Values;
  double Weight = 1.0;

  int Dimension() const { return this->Geometry ? 3 : static_cast<int>(this->Values.cols()); }
};

struct FanSet
{
  using FloatMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using MaskMatrix = Eigen::Matrix<unsigned char, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  int Spokes = 0, Samples = 0, Dimension = 0;
  /// #V × S·R·d: vertex v's value c of sample j of spoke s at ((s·R + j)·d + c).
  FloatMatrix Values;
  /// #V × S·R: 1 where the sample is available.
  MaskMatrix Mask;
  /// #V×3: the unit polar base (spoke 0's direction in the tangent plane) and the normal.
  Eigen::MatrixXd PolarBase, Normals;

  int NumberOfFans() const { return static_cast<int>(this->Values.rows()); }
  int ValuesPerSpoke() const { return this->Samples * this->Dimension; }
};

/// Fans as the comparison reads them, wherever they are stored (a FanSet, or the arrays of a
/// vtkGeodesicFans output, without a copy): Count fans, Values and Mask laid out as in FanSet.
struct FanView
{
  int Spokes = 0, Samples = 0, Dimension = 0, Count = 0;
  const float* Values = nullptr;
  const unsigned char* Mask = nullptr;
};

inline FanView ViewOf(const FanSet& fans)
{
  return { fans.Spokes, fans.Samples, fans.Dimension, fans.NumberOfFans(), fans.Values.data(),
    fans.Mask.data() };
}

/// The sample points of vertex v's fan (S·R, spoke-major) and which were reached; paths
/// (optional) receives every spoke's polyline (S, see StraightestGeodesics::Trace).
SELFSIMFANS_EXPORT void FanPoints(const StraightestGeodesics& geodesics, int v,
  const FanOptions& options, std::vector<SurfacePoint>& points, std::vector<unsigned char>& mask,
  std::vector<std::vector<SurfacePoint>>* paths = nullptr);

/**
 * The fans of every vertex with the signals concatenated in order (normals #V×3 unit: the
 * geometry signal's frames, the polar bases' tangent planes and FanSet::Normals; required with
 * geometry, else may be empty). Throws selfsim::Error for bad options or signals (no signal, a
 * signal array of the wrong size, a weight ≤ 0). Parallel and independent of the thread count;
 * returns false when progress asked to stop (fans then incomplete).
 */
SELFSIMFANS_EXPORT bool ComputeFans(const StraightestGeodesics& geodesics,
  const Eigen::MatrixXd& normals, const std::vector<FanSignal>& signals, const FanOptions& options,
  FanSet& fans, const ProgressCallback& progress = {});

/**
 * For every vertex v with selected[v] != 0, the mean of v and its fan's sample points weighted
 * by exp(−r²/(2σ²)), r the arc length from v (v itself at r = 0; unavailable samples left out),
 * into means (#V×3; unselected rows are v's position). The kernel of fan filtering
 * (Algorithms.md §10.6). Parallel, independent of the thread count.
 */
SELFSIMFANS_EXPORT void FanGaussianMeans(const StraightestGeodesics& geodesics,
  const FanOptions& options, double sigma, const std::vector<unsigned char>& selected,
  Eigen::MatrixXd& means);

struct FanMatch
{
  double Distance = std::numeric_limits<double>::infinity();
  /// p's spoke s matches q's spoke (s + Shift) mod S.
  int Shift = 0;
  /// The continuous rotation from p's polar base to its match at q (conformal radians, [0, 2π)).
  double Rotation = 0.0;
};

/// The best shift and rotation from the distances of every shift (S values): the smallest
/// (first on ties), refined between spokes by the parabola through its neighbours.
SELFSIMFANS_EXPORT FanMatch BestShift(const std::vector<double>& shifts);

/// D(p, q) with the best shift and rotation. work: any buffer (reused between calls).
SELFSIMFANS_EXPORT FanMatch CompareFans(
  const FanView& fans, int p, int q, std::vector<double>& work);

/// D(p, q) for every q (parallel): distance, shift and rotation (Count each).
SELFSIMFANS_EXPORT void CompareToAll(const FanView& fans, int p, Eigen::VectorXd& distance,
  Eigen::VectorXi& shift, Eigen::VectorXd& rotation);
} // namespace selfsim

#endif
