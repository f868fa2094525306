#include "core/flow/flow_field.hpp"

#include <cmath>
#include <cstddef>

namespace aar {

const char* FlowTermName(FlowTerm term) noexcept {
  switch (term) {
    case kFlowFreeStream:
      return "free_stream";
    case kFlowTankerWake:
      return "tanker_wake";
    case kFlowSlipstream:
      return "slipstream";
    case kFlowReceiverBowWave:
      return "bow_wave";
    case kFlowTurbulence:
      return "turbulence";
    case kFlowTermCount:
      break;
  }
  return "unknown";
}

FreeStreamAxes MakeFreeStreamAxes(double alpha, double beta, const Quat& q_WT) noexcept {
  FreeStreamAxes axes;
  axes.x_S_T =
      -Vec3(std::cos(alpha) * std::cos(beta), std::sin(beta), std::sin(alpha) * std::cos(beta));
  const Vec3 g_T = q_WT.conjugate() * Vec3::UnitZ();
  Vec3 z = g_T - g_T.dot(axes.x_S_T) * axes.x_S_T;
  if (z.norm() < 1e-9) z = Vec3::UnitZ() - axes.x_S_T.z() * axes.x_S_T;
  axes.z_S_T = z.normalized();
  axes.y_S_T = axes.z_S_T.cross(axes.x_S_T);
  return axes;
}

FlowStatus EvaluateFlowField(const FlowFieldParams& params, FlowFieldWorkspace& workspace,
                             const FlowFieldInputs& inputs, std::span<const Vec3> p_T,
                             std::span<Vec3> v, std::span<FlowTermIncrements> increments) noexcept {
  const std::size_t n = p_T.size();
  if (n > static_cast<std::size_t>(kMaxFlowPoints)) return FlowStatus::kTooManyPoints;
  if (v.size() != n || (!increments.empty() && increments.size() != n)) {
    return FlowStatus::kSizeMismatch;
  }
  const bool turbulence_on = params.turbulence_enabled && inputs.turbulence != nullptr;
  if (turbulence_on && inputs.turbulence->history.size() != params.turbulence.history_size()) {
    return FlowStatus::kTurbulenceStateMismatch;
  }
  workspace.axes = MakeFreeStreamAxes(inputs.alpha, inputs.beta, inputs.q_WT);
  const FreeStreamAxes& axes = workspace.axes;
  auto& dv = workspace.dv_T;

  // each term, term by term, into the workspace (T axes)
  const Vec3 free_stream_T = params.airspeed * axes.x_S_T;
  for (std::size_t i = 0; i < n; ++i) dv[kFlowFreeStream][i] = free_stream_T;
  for (std::size_t i = 0; i < n; ++i) {
    dv[kFlowTankerWake][i] =
        params.tanker_wake_enabled
            ? WakeVortexVelocity(params.tanker_wake, p_T[i], axes.x_S_T, axes.z_S_T)
            : Vec3::Zero();
  }
  for (std::size_t i = 0; i < n; ++i) {
    dv[kFlowSlipstream][i] = params.slipstream_enabled
                                 ? SlipstreamVelocity(params.slipstream, axes, p_T[i])
                                 : Vec3::Zero();
  }

  // the bow wave: into R, look up, back into T
  auto& bow = dv[kFlowReceiverBowWave];
  if (params.bow_wave_enabled && params.receiver_table && inputs.receiver_present) {
    const ReceiverFlowTable& table = *params.receiver_table;
    const Mat3 R_TR = inputs.q_TR.toRotationMatrix();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 p_R = R_TR.transpose() * (p_T[i] - inputs.p_TR);
      bow[i] = R_TR * table.Increment_R(p_R, inputs.receiver_airspeed_mps,
                                        inputs.receiver_alpha_rad, inputs.receiver_beta_rad);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) bow[i] = Vec3::Zero();
  }

  // the gust, frozen along the free stream: flight-path axes G = (-x_S, -y_S, z_S) into T
  auto& gust = dv[kFlowTurbulence];
  if (turbulence_on) {
    for (std::size_t i = 0; i < n; ++i) {
      const double distance_aft = (p_T[i] - params.turbulence_reference_T).dot(axes.x_S_T);
      const Vec3 g_G = params.turbulence.GustAft(*inputs.turbulence, distance_aft);
      gust[i] = -g_G.x() * axes.x_S_T - g_G.y() * axes.y_S_T + g_G.z() * axes.z_S_T;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) gust[i] = Vec3::Zero();
  }

  // the rotation from T into the output axes
  Mat3 R_OT = Mat3::Identity();
  if (inputs.frame == FlowFrame::kAir) {
    R_OT = RotationWA(inputs.q_WT).transpose() * inputs.q_WT.toRotationMatrix();
  } else if (inputs.frame == FlowFrame::kWorld) {
    R_OT = inputs.q_WT.toRotationMatrix();
  }

  // sum and express
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 total = Vec3::Zero();
    for (int k = 0; k < kFlowTermCount; ++k) total += dv[static_cast<std::size_t>(k)][i];
    v[i] = R_OT * total;
    if (!increments.empty()) {
      for (int k = 0; k < kFlowTermCount; ++k) {
        increments[i][static_cast<std::size_t>(k)] = R_OT * dv[static_cast<std::size_t>(k)][i];
      }
    }
  }
  return FlowStatus::kOk;
}

}  // namespace aar
