// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimFanQuantization.h
 * @brief Spokes quantised by a tree-structured vector quantiser, and fan comparisons by table
 * lookups (Documentation/Algorithms.md §10.5; Zelinka & Garland 2004, §3.5).
 *
 * No VTK inside. Every spoke of a fan is a vector of R·d values. A binary tree of codewords is
 * grown by 2-means splits of its leaves (the leaf of largest distortion first) until it has the
 * asked number of leaves; a spoke's code is the leaf reached by descending to the nearer child
 * at every node. The squared distances between all pairs of codewords are tabulated, so that
 * D_k(p, q) = Σ_s T[code_p(s), code_q(s + k)] (the paper's symmetric comparison). The
 * asymmetric comparison (the default) keeps p exact: D_k = Σ_s ‖P_s − c(code_q(s + k))‖² − E_q,
 * its table rows computed per query (S·K distances), E_q = Σ_s ‖Q_s − c(code_q(s))‖² q's own
 * quantisation error, which every shift contains on average and which is subtracted. A spoke
 * with an unavailable sample gets no code, and a fan with such a spoke is compared exactly
 * (CompareFans) instead.
 */
#ifndef selfsimFanQuantization_h
#define selfsimFanQuantization_h

#include "SelfSimFansModule.h"
#include "selfsimGeodesicFans.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace selfsim
{
class SELFSIMFANS_EXPORT SpokeQuantizer
{
public:
  /// No spoke code (a spoke with an unavailable sample).
  static constexpr std::uint16_t NoCode = 0xFFFF;

  /**
   * Trains on the complete spokes of fans (at most maximumTraining of them, drawn evenly) a
   * tree of `codewords` leaves (2 to 65535), deterministic. Throws selfsim::Error without
   * complete spokes.
   */
  void Train(const FanView& fans, int codewords, int maximumTraining = 200000);

  int NumberOfCodewords() const { return static_cast<int>(this->Codewords.rows()); }
  int Dimension() const { return static_cast<int>(this->Codewords.cols()); }

  /// The code of one spoke (Dimension() values).
  std::uint16_t Encode(const float* spoke) const;

  /// Codes of every spoke of every fan (Count × S, fan-major): NoCode where a sample is missing;
  /// errors (optional) receives every fan's E_q (Count; over its coded spokes).
  void EncodeAll(const FanView& fans, std::vector<std::uint16_t>& codes,
    std::vector<float>* errors = nullptr) const;

  /// ‖codeword a − codeword b‖² (the table is kept for at most 4096 codewords).
  float Distance(std::uint16_t a, std::uint16_t b) const
  {
    return this->Table(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
  }

  /**
   * D(p, q) for every q with p's fan against all (as CompareToAll, parallel): by lookups where
   * both fans have every spoke coded, exactly otherwise. codes and errors from EncodeAll;
   * symmetric: the paper's code-pair table instead of the asymmetric rows.
   */
  void CompareToAll(const FanView& fans, const std::vector<std::uint16_t>& codes,
    const std::vector<float>& errors, int p, Eigen::VectorXd& distance, Eigen::VectorXi& shift,
    Eigen::VectorXd& rotation, bool symmetric = false) const;

private:
  struct Node
  {
    Eigen::VectorXf Centroid;
    int Children[2] = { -1, -1 };
    int Leaf = -1;
  };
  std::vector<Node> Nodes;
  Eigen::MatrixXf Codewords;
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Table;
};
} // namespace selfsim

#endif
