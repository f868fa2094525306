#pragma once
/// \file
/// The receiver's flow field as a table (seed §2.3, Fig. 8; DESIGN §4.4): the velocity increment
/// of the air around the receiver on a regular grid over a box in receiver body axes R, for
/// several airspeeds V, angles of attack alpha and sideslip angles beta. The file format is
/// specified in docs/flow_table_format.md (version 1).
///
/// Lookup (ReceiverFlowTable::Increment_R) is multilinear, i.e. the tensor product of linear
/// interpolations in x, y, z, V, alpha and beta:
/// \f[ \Delta\mathbf{v}(\mathbf{p}, V, \alpha, \beta) = \sum_{c \in \{0,1\}^6}
///     \prod_{d=1}^{6} w_d^{c_d}\, \Delta\mathbf{v}_c, \quad w_d^1 = t_d,\ w_d^0 = 1 - t_d, \f]
/// with t_d the fractional position in the cell along dimension d. It is exact for fields that
/// are linear in each variable separately and continuous across cells. Outside the box the
/// increment is zero (the paper's rule; the field jumps to zero at the box faces, so the box
/// must be large enough for the increment at its faces to be small). Outside the tabulated
/// (V, alpha, beta) range each of the three is clamped to its end value (no extrapolation).
/// Real-time safe: the lookup neither allocates nor throws. Loading is not.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/common/frames.hpp"

namespace aar {

/// Largest grid a table may have (nodes per flight condition) [-].
inline constexpr std::size_t kMaxFlowTableNodes = 10'000'000;
/// Largest number of flight conditions a table may have [-].
inline constexpr std::size_t kMaxFlowTableCases = 10'000;

/// The contents of a flow table: grid, flight-condition axes and the increments.
struct ReceiverFlowTableData {
  Vec3 box_min_R = Vec3::Zero();       ///< grid node (0,0,0) in R, from the reference point [m]
  Vec3 spacing_R = Vec3::Ones();       ///< grid spacing along x, y, z of R [m]
  std::array<int, 3> points{2, 2, 2};  ///< nodes along x, y, z (each >= 2) [-]
  std::vector<double> airspeeds;       ///< true airspeeds, strictly increasing (n_V >= 1) [m/s]
  std::vector<double> alphas;  ///< angles of attack, strictly increasing (n_alpha >= 1) [rad]
  std::vector<double> betas;   ///< sideslip angles, strictly increasing (n_beta >= 1) [rad]
  /// Increments in R, (n_V n_alpha n_beta) cases of (n_x n_y n_z) nodes [m/s]; index
  /// ((i_V n_alpha + i_alpha) n_beta + i_beta) n_nodes + (k n_y + j) n_x + i.
  std::vector<Vec3> increments_R;
  std::string comment;  ///< free text written as '#' lines after the header (provenance)
};

/// A validated, immutable flow table with a real-time safe multilinear lookup.
class ReceiverFlowTable {
 public:
  /// Validates `data` (shapes, finite and increasing axes, positive spacing, finite values no
  /// larger than IncrementBound) and takes it. Throws InputError naming `origin` and the problem.
  /// Not real-time safe.
  ReceiverFlowTable(ReceiverFlowTableData data, const std::string& origin);

  /// Velocity increment of the air [m/s], in R, at p_R (relative to the receiver reference
  /// point, in R) [m] for true airspeed [m/s], angle of attack [rad] and sideslip [rad]. Zero
  /// outside the box; V, alpha, beta clamped to the tabulated range. Real-time safe.
  [[nodiscard]] Vec3 Increment_R(const Vec3& p_R, double airspeed_mps, double alpha_rad,
                                 double beta_rad) const noexcept;

  /// Increment_R at each of `p_R` [m] into `v_R` [m/s] (same size; nothing is written otherwise)
  /// for one flight condition, bit-identical to it: the flight-condition cells are located once
  /// per call and the cases whose weight is zero are skipped as a whole. Real-time safe.
  void Increments_R(std::span<const Vec3> p_R, double airspeed_mps, double alpha_rad,
                    double beta_rad, std::span<Vec3> v_R) const noexcept;
  /// True if p_R [m] lies in the closed box. Real-time safe.
  [[nodiscard]] bool Contains(const Vec3& p_R) const noexcept;

  /// The table's contents.
  [[nodiscard]] const ReceiverFlowTableData& data() const noexcept { return data_; }

  /// Upper corner of the box in R [m].
  [[nodiscard]] Vec3 box_max_R() const noexcept { return box_max_R_; }

 private:
  ReceiverFlowTableData data_;
  Vec3 box_max_R_;
  std::size_t nodes_per_case_ = 0;
};

/// Largest admissible |increment| of a table as a multiple of its largest airspeed [-]. In
/// potential flow about a closed smooth body the perturbation is bounded by the free stream:
/// |u| = V at a stagnation point, |u| <= V on a sphere (|u|^2 = V^2 (1 - 3/4 sin^2 theta)) and
/// |u| = V everywhere on a circular cylinder in crossflow (surface speed 2 V sin theta); a
/// lifting line with cores r_c = 0.1 S/b adds at most Gamma_0/(4 pi r_c) = 0.51 C_L V (< 0.8 V
/// for C_L < 1.6). So |u| <= 2 V_max holds with margin for any physical table, and a value
/// beyond it is a singularity of the model or a corrupt file.
inline constexpr double kMaxIncrementPerAirspeed = 2.0;

/// The bound on |increment| of `data` [m/s]: kMaxIncrementPerAirspeed times its largest
/// airspeed (0 without airspeeds).
double IncrementBound(const ReceiverFlowTableData& data) noexcept;

/// Describes the first increment of `data` (shapes as ReceiverFlowTableData) beyond
/// IncrementBound: "case V .. m/s, alpha .. deg, beta .. deg, node (i, j, k) at R = (x, y, z) m:
/// |increment| .. m/s exceeds 2 V_max = .. m/s"; empty if there is none. Not real-time safe.
std::string FindUnboundedIncrement(const ReceiverFlowTableData& data);

/// The grid indices (i, j, k) of node index `node` of a case of `data` (x fastest) [-].
std::array<std::size_t, 3> FlowTableNodeIndices(const ReceiverFlowTableData& data,
                                                std::size_t node) noexcept;

/// The place in R of node index `node` of a case of `data` [m].
Vec3 FlowTableNodePosition_R(const ReceiverFlowTableData& data, std::size_t node) noexcept;

/// "node (i, j, k) at R = (x, y, z) m" for node index `node` of a case of `data`. Not real-time
/// safe.
std::string FlowTableNodeName(const ReceiverFlowTableData& data, std::size_t node);

/// "|increment| X m/s exceeds 2 V_max = B m/s" for `magnitude` and `bound` [m/s]. Not real-time
/// safe.
std::string FlowTableExcessText(double magnitude, double bound);

}  // namespace aar
