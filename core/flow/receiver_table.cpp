#include "core/flow/receiver_table.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <utility>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"

namespace aar {
namespace {

/// Locates `value` on a strictly increasing axis: lower index and fraction in [0, 1];
/// clamped at the ends; a single-value axis gives (0, 0).
void LocateOnAxis(const std::vector<double>& axis, double value, std::size_t& i0,
                  double& t) noexcept {
  const std::size_t n = axis.size();
  if (n == 1 || !(value > axis.front())) {
    i0 = 0;
    t = 0.0;
    return;
  }
  if (value >= axis.back()) {
    i0 = n - 2;
    t = 1.0;
    return;
  }
  const auto it = std::upper_bound(axis.begin(), axis.end(), value);
  i0 = static_cast<std::size_t>(it - axis.begin()) - 1;
  t = (value - axis[i0]) / (axis[i0 + 1] - axis[i0]);
}

}  // namespace

std::array<std::size_t, 3> FlowTableNodeIndices(const ReceiverFlowTableData& data,
                                                std::size_t node) noexcept {
  const auto nx = static_cast<std::size_t>(data.points[0]);
  const auto ny = static_cast<std::size_t>(data.points[1]);
  return {node % nx, (node / nx) % ny, node / (nx * ny)};
}

Vec3 FlowTableNodePosition_R(const ReceiverFlowTableData& data, std::size_t node) noexcept {
  const std::array<std::size_t, 3> ijk = FlowTableNodeIndices(data, node);
  return data.box_min_R + Vec3(static_cast<double>(ijk[0]) * data.spacing_R.x(),
                               static_cast<double>(ijk[1]) * data.spacing_R.y(),
                               static_cast<double>(ijk[2]) * data.spacing_R.z());
}

/// "node (i, j, k) at R = (x, y, z) m" for node index `node` of a case of `data`.
std::string FlowTableNodeName(const ReceiverFlowTableData& data, std::size_t node) {
  const std::array<std::size_t, 3> ijk = FlowTableNodeIndices(data, node);
  const Vec3 p = FlowTableNodePosition_R(data, node);
  std::ostringstream s;
  s << "node (" << ijk[0] << ", " << ijk[1] << ", " << ijk[2] << ") at R = (" << p.x() << ", "
    << p.y() << ", " << p.z() << ") m";
  return s.str();
}

/// "|increment| X m/s exceeds 2 V_max = B m/s".
std::string FlowTableExcessText(double magnitude, double bound) {
  std::ostringstream s;
  s << std::setprecision(4) << "|increment| " << magnitude << " m/s exceeds "
    << kMaxIncrementPerAirspeed << " V_max = " << bound
    << " m/s (a potential-flow increment is bounded by the free stream)";
  return s.str();
}

double IncrementBound(const ReceiverFlowTableData& data) noexcept {
  return data.airspeeds.empty() ? 0.0 : kMaxIncrementPerAirspeed * data.airspeeds.back();
}

std::string FindUnboundedIncrement(const ReceiverFlowTableData& data) {
  const double bound = IncrementBound(data);
  const std::size_t nodes = static_cast<std::size_t>(data.points[0]) *
                            static_cast<std::size_t>(data.points[1]) *
                            static_cast<std::size_t>(data.points[2]);
  const std::size_t n_alpha = data.alphas.size();
  const std::size_t n_beta = data.betas.size();
  if (nodes == 0 || n_alpha == 0 || n_beta == 0) return "";
  for (std::size_t n = 0; n < data.increments_R.size(); ++n) {
    const double magnitude = data.increments_R[n].norm();
    if (!(magnitude > bound)) continue;
    const std::size_t c = n / nodes;
    std::ostringstream s;
    s << "case V " << data.airspeeds[std::min(c / (n_alpha * n_beta), data.airspeeds.size() - 1)]
      << " m/s, alpha " << data.alphas[(c / n_beta) % n_alpha] * kRadToDeg << " deg, beta "
      << data.betas[c % n_beta] * kRadToDeg << " deg, " << FlowTableNodeName(data, n % nodes)
      << ": " << FlowTableExcessText(magnitude, bound);
    return s.str();
  }
  return "";
}

ReceiverFlowTable::ReceiverFlowTable(ReceiverFlowTableData data, const std::string& origin)
    : data_(std::move(data)) {
  auto fail = [&](const std::string& problem) { return InputError(origin + ": " + problem); };
  if (!data_.box_min_R.allFinite()) throw fail("box_min_m: non-finite");
  for (int d = 0; d < 3; ++d) {
    if (!(data_.spacing_R[d] > 0.0) || !std::isfinite(data_.spacing_R[d])) {
      throw fail("spacing_m: spacing must be positive and finite");
    }
    if (data_.points[static_cast<std::size_t>(d)] < 2) throw fail("points: each must be >= 2");
  }
  nodes_per_case_ = static_cast<std::size_t>(data_.points[0]) *
                    static_cast<std::size_t>(data_.points[1]) *
                    static_cast<std::size_t>(data_.points[2]);
  if (nodes_per_case_ > kMaxFlowTableNodes) throw fail("points: grid too large");
  for (const auto* axis : {&data_.airspeeds, &data_.alphas, &data_.betas}) {
    if (axis->empty()) throw fail("flight-condition axis is empty");
    for (std::size_t i = 0; i < axis->size(); ++i) {
      if (!std::isfinite((*axis)[i])) throw fail("flight-condition axis: non-finite value");
      if (i > 0 && !((*axis)[i] > (*axis)[i - 1])) {
        throw fail("flight-condition axis: values must be strictly increasing");
      }
    }
  }
  const std::size_t cases = data_.airspeeds.size() * data_.alphas.size() * data_.betas.size();
  if (cases > kMaxFlowTableCases) throw fail("too many flight conditions");
  if (data_.increments_R.size() != cases * nodes_per_case_) {
    throw fail("expected " + std::to_string(cases * nodes_per_case_) + " increments, got " +
               std::to_string(data_.increments_R.size()));
  }
  for (const Vec3& v : data_.increments_R) {
    if (!v.allFinite()) throw fail("non-finite increment");
  }
  if (const std::string excess = FindUnboundedIncrement(data_); !excess.empty()) {
    throw fail(excess);
  }
  for (int d = 0; d < 3; ++d) {
    box_max_R_[d] =
        data_.box_min_R[d] +
        data_.spacing_R[d] * static_cast<double>(data_.points[static_cast<std::size_t>(d)] - 1);
  }
}

bool ReceiverFlowTable::Contains(const Vec3& p_R) const noexcept {
  for (int d = 0; d < 3; ++d) {
    if (!(p_R[d] >= data_.box_min_R[d] && p_R[d] <= box_max_R_[d])) return false;
  }
  return true;
}

Vec3 ReceiverFlowTable::Increment_R(const Vec3& p_R, double airspeed_mps, double alpha_rad,
                                    double beta_rad) const noexcept {
  if (!Contains(p_R)) return Vec3::Zero();
  // cell and fraction along x, y, z
  std::array<std::size_t, 3> i0{};
  std::array<double, 3> t{};
  for (int d = 0; d < 3; ++d) {
    const auto du = static_cast<std::size_t>(d);
    const double s = (p_R[d] - data_.box_min_R[d]) / data_.spacing_R[d];
    const auto last = static_cast<std::size_t>(data_.points[du] - 2);
    const double cell = std::floor(s);
    i0[du] = cell >= static_cast<double>(last) ? last : static_cast<std::size_t>(cell);
    t[du] = std::clamp(s - static_cast<double>(i0[du]), 0.0, 1.0);
  }
  // cell and fraction along V, alpha, beta (clamped)
  std::array<std::size_t, 3> c0{};
  std::array<double, 3> tc{};
  LocateOnAxis(data_.airspeeds, airspeed_mps, c0[0], tc[0]);
  LocateOnAxis(data_.alphas, alpha_rad, c0[1], tc[1]);
  LocateOnAxis(data_.betas, beta_rad, c0[2], tc[2]);
  const std::size_t n_alpha = data_.alphas.size();
  const std::size_t n_beta = data_.betas.size();
  const auto nx = static_cast<std::size_t>(data_.points[0]);
  const auto ny = static_cast<std::size_t>(data_.points[1]);

  Vec3 sum = Vec3::Zero();
  for (int corner = 0; corner < 64; ++corner) {
    std::array<std::size_t, 6> idx{};
    double w = 1.0;
    for (std::size_t d = 0; d < 6; ++d) {
      const bool up = ((corner >> d) & 1) != 0;
      const double f = d < 3 ? t[d] : tc[d - 3];
      w *= up ? f : 1.0 - f;
      idx[d] = (d < 3 ? i0[d] : c0[d - 3]) + (up ? 1u : 0u);
    }
    if (w == 0.0) continue;  // also keeps single-value axes (t = 0) inside their range
    const std::size_t case_index = (idx[3] * n_alpha + idx[4]) * n_beta + idx[5];
    const std::size_t node = (idx[2] * ny + idx[1]) * nx + idx[0];
    sum += w * data_.increments_R[case_index * nodes_per_case_ + node];
  }
  return sum;
}

void ReceiverFlowTable::Increments_R(std::span<const Vec3> p_R, double airspeed_mps,
                                     double alpha_rad, double beta_rad,
                                     std::span<Vec3> v_R) const noexcept {
  if (v_R.size() != p_R.size()) return;
  // cell and fraction along V, alpha, beta (clamped), once
  std::array<std::size_t, 3> c0{};
  std::array<double, 3> tc{};
  LocateOnAxis(data_.airspeeds, airspeed_mps, c0[0], tc[0]);
  LocateOnAxis(data_.alphas, alpha_rad, c0[1], tc[1]);
  LocateOnAxis(data_.betas, beta_rad, c0[2], tc[2]);
  const std::size_t n_alpha = data_.alphas.size();
  const std::size_t n_beta = data_.betas.size();
  const auto nx = static_cast<std::size_t>(data_.points[0]);
  const auto ny = static_cast<std::size_t>(data_.points[1]);
  // the eight cases (corner bits 3, 4, 5 of Increment_R): first node and the three factors
  std::array<std::size_t, 8> case_start{};
  std::array<std::array<double, 3>, 8> case_factor{};
  std::array<bool, 8> case_used{};
  for (std::size_t k = 0; k < 8; ++k) {
    std::array<std::size_t, 3> idx{};
    bool used = true;
    for (std::size_t d = 0; d < 3; ++d) {
      const bool up = ((k >> d) & 1u) != 0;
      case_factor[k][d] = up ? tc[d] : 1.0 - tc[d];
      idx[d] = c0[d] + (up ? 1u : 0u);
      used = used && case_factor[k][d] != 0.0;
    }
    case_used[k] = used;
    if (used) case_start[k] = ((idx[0] * n_alpha + idx[1]) * n_beta + idx[2]) * nodes_per_case_;
  }
  for (std::size_t i = 0; i < p_R.size(); ++i) {
    const Vec3& p = p_R[i];
    if (!Contains(p)) {
      v_R[i] = Vec3::Zero();
      continue;
    }
    // cell and fraction along x, y, z
    std::array<std::size_t, 3> i0{};
    std::array<double, 3> t{};
    for (int d = 0; d < 3; ++d) {
      const auto du = static_cast<std::size_t>(d);
      const double s = (p[d] - data_.box_min_R[d]) / data_.spacing_R[d];
      const auto last = static_cast<std::size_t>(data_.points[du] - 2);
      const double cell = std::floor(s);
      i0[du] = cell >= static_cast<double>(last) ? last : static_cast<std::size_t>(cell);
      t[du] = std::clamp(s - static_cast<double>(i0[du]), 0.0, 1.0);
    }
    // the eight spatial corners' weights (fx fy) fz and nodes, once per point
    std::array<double, 8> w_node{};
    std::array<std::size_t, 8> node{};
    for (std::size_t c = 0; c < 8; ++c) {
      double w = 1.0;
      std::array<std::size_t, 3> node_idx{};
      for (std::size_t d = 0; d < 3; ++d) {
        const bool up = ((c >> d) & 1u) != 0;
        w *= up ? t[d] : 1.0 - t[d];
        node_idx[d] = i0[d] + (up ? 1u : 0u);
      }
      w_node[c] = w;
      node[c] = (node_idx[2] * ny + node_idx[1]) * nx + node_idx[0];
    }
    // the corners in Increment_R's order (x fastest, beta slowest) with its products
    // ((((fx fy) fz) fV) falpha) fbeta
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = 0; k < 8; ++k) {
      if (!case_used[k]) continue;
      const std::array<double, 3>& f = case_factor[k];
      const Vec3* values = data_.increments_R.data() + case_start[k];
      for (std::size_t c = 0; c < 8; ++c) {
        const double w = w_node[c] * f[0] * f[1] * f[2];
        if (w == 0.0) continue;
        sum += w * values[node[c]];
      }
    }
    v_R[i] = sum;
  }
}

}  // namespace aar
