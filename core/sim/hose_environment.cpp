#include "core/sim/hose_environment.hpp"

#include <cmath>
#include <utility>

namespace aar {

HoseEnvironment::HoseEnvironment(EnvironmentParams params) : params_(std::move(params)) {}

EnvironmentState HoseEnvironment::MakeState() const {
  return MakeState(params_.flow.turbulence.params().seed);
}

EnvironmentState HoseEnvironment::MakeState(std::uint64_t turbulence_seed) const {
  EnvironmentState s;
  if (params_.flow.turbulence_enabled) {
    s.turbulence = params_.flow.turbulence.MakeState(turbulence_seed);
  }
  return s;
}

HoseFrame HoseEnvironment::Frame(const AircraftKinematics& tanker,
                                 const EnvironmentState& state) const noexcept {
  HoseFrame f;
  const Mat3 R_WT = tanker.q_WB.toRotationMatrix();
  f.R_WA = RotationWA(tanker.q_WB);
  f.R_TA = R_WT.transpose() * f.R_WA;
  f.w_WT_W = R_WT * tanker.w_WB_B;
  const Vec3 r = R_WT * params_.exit_T;
  const Vec3 dw =
      state.has_previous ? Vec3((f.w_WT_W - state.w_WT_W) / params_.dt_s) : Vec3::Zero();
  f.p_WH = tanker.p_WB + r;
  f.v_WH = tanker.v_WB + f.w_WT_W.cross(r);
  f.a_WH = tanker.a_WB + dw.cross(r) + f.w_WT_W.cross(f.w_WT_W.cross(r));
  // heading rate from the motion of the body x axis's horizontal projection
  const Vec3 x_b = R_WT.col(0);
  const Vec3 x_b_dot = f.w_WT_W.cross(x_b);
  const double h2 = x_b.x() * x_b.x() + x_b.y() * x_b.y();
  f.heading_rate = h2 > 1e-12 ? (x_b.x() * x_b_dot.y() - x_b.y() * x_b_dot.x()) / h2 : 0.0;
  f.w_A = Vec3(0.0, 0.0, f.heading_rate);
  f.dw_A = Vec3(0.0, 0.0,
                state.has_previous ? (f.heading_rate - state.heading_rate) / params_.dt_s : 0.0);
  return f;
}

HoseFrame FrameAfter(const HoseFrame& frame, double dt) noexcept {
  HoseFrame f = frame;
  f.p_WH = frame.p_WH + dt * frame.v_WH + 0.5 * dt * dt * frame.a_WH;
  f.v_WH = frame.v_WH + dt * frame.a_WH;
  // A turned over the step at its mean rate w + dw dt / 2 (exact for a steady roll-in of the
  // heading rate about A's fixed vertical axis), the tanker at its rate
  const Vec3 turn_A = dt * (frame.w_A + 0.5 * dt * frame.dw_A);
  const double angle_A = turn_A.norm();
  if (angle_A > 0.0) f.R_WA = frame.R_WA * Mat3(Eigen::AngleAxisd(angle_A, turn_A / angle_A));
  const Vec3 turn_W = dt * frame.w_WT_W;
  const double angle_W = turn_W.norm();
  const Mat3 R_WT = frame.R_WA * frame.R_TA.transpose();
  const Mat3 R_WT_after =
      angle_W > 0.0 ? Mat3(Eigen::AngleAxisd(angle_W, turn_W / angle_W) * R_WT) : R_WT;
  f.R_TA = R_WT_after.transpose() * f.R_WA;
  f.w_A = frame.w_A + dt * frame.dw_A;
  f.heading_rate = f.w_A.z();
  return f;
}

HoseFrame RootFrame(const HoseFrame& exit_frame, const Vec3& offset_A, const Vec3& rate_A,
                    const Vec3& acceleration_A) noexcept {
  HoseFrame f = exit_frame;
  const Vec3& w = exit_frame.w_A;
  f.p_WH += exit_frame.R_WA * offset_A;
  f.v_WH += exit_frame.R_WA * (rate_A + w.cross(offset_A));
  f.a_WH += exit_frame.R_WA * (acceleration_A + 2.0 * w.cross(rate_A) +
                               exit_frame.dw_A.cross(offset_A) + w.cross(w.cross(offset_A)));
  f.root_offset_A = exit_frame.root_offset_A + offset_A;
  return f;
}

bool HoseEnvironment::Air(const SimInputs& inputs, const HoseFrame& frame,
                          const EnvironmentState& state, EnvironmentWorkspace& workspace,
                          std::span<const Vec3> p_A, std::span<Vec3> air_A,
                          bool with_gusts) const noexcept {
  const std::size_t n = p_A.size();
  if (n > workspace.p_T.size() || air_A.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i)
    workspace.p_T[i] = params_.exit_T + frame.R_TA * (frame.root_offset_A + p_A[i]);
  FlowFieldInputs in;
  const AircraftKinematics& t = inputs.tanker;
  in.alpha = t.alpha_rad;
  in.beta = t.beta_rad;
  in.q_WT = t.q_WB;
  in.frame = FlowFrame::kTanker;
  if (inputs.receiver_present) {
    const AircraftKinematics& r = inputs.receiver;
    const Quat q_TW = t.q_WB.conjugate();
    in.receiver_present = true;
    in.p_TR = q_TW * (r.p_WB - t.p_WB);
    in.q_TR = (q_TW * r.q_WB).normalized();
    in.receiver_airspeed_mps = r.true_airspeed_mps;
    in.receiver_alpha_rad = r.alpha_rad;
    in.receiver_beta_rad = r.beta_rad;
  }
  in.turbulence = params_.flow.turbulence_enabled && with_gusts ? &state.turbulence : nullptr;
  const std::span<const Vec3> points(workspace.p_T.data(), n);
  const std::span<FlowTermIncrements> terms(workspace.terms.data(), n);
  if (EvaluateFlowField(params_.flow, workspace.flow, in, points, air_A, terms) !=
      FlowStatus::kOk) {
    for (Vec3& v : air_A) v.setZero();
    return false;
  }
  // the free stream at the actual airspeed and air data, the other terms as computed
  const double ca = std::cos(t.alpha_rad);
  const double sa = std::sin(t.alpha_rad);
  const double cb = std::cos(t.beta_rad);
  const double sb = std::sin(t.beta_rad);
  const Vec3 free_T = -t.true_airspeed_mps * Vec3(ca * cb, sb, sa * cb);
  const Mat3 R_AT = frame.R_TA.transpose();
  const Vec3 exit_motion_A = frame.R_WA.transpose() * (frame.v_WH - t.v_WB);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 u_T = free_T;
    for (int k = 0; k < kFlowTermCount; ++k) {
      if (k != kFlowFreeStream) u_T += terms[i][static_cast<std::size_t>(k)];
    }
    air_A[i] = R_AT * u_T - exit_motion_A;
  }
  return true;
}

void HoseEnvironment::Advance(const HoseFrame& frame, EnvironmentState& state) const noexcept {
  state.has_previous = true;
  state.w_WT_W = frame.w_WT_W;
  state.heading_rate = frame.heading_rate;
  if (params_.flow.turbulence_enabled) params_.flow.turbulence.Advance(state.turbulence);
}

bool KinematicsFinite(const AircraftKinematics& k) noexcept {
  return k.p_WB.allFinite() && k.v_WB.allFinite() && k.a_WB.allFinite() &&
         k.q_WB.coeffs().allFinite() && k.w_WB_B.allFinite() &&
         std::isfinite(k.true_airspeed_mps) && std::isfinite(k.alpha_rad) &&
         std::isfinite(k.beta_rad) && std::isfinite(k.pressure_altitude_m);
}

SimInputs SteadyFlightInputs(const FlightCondition& flight) noexcept {
  SimInputs in;
  AircraftKinematics& t = in.tanker;
  const double alpha = flight.angle_of_attack_rad;
  const double beta = flight.sideslip_rad;
  const double v = flight.true_airspeed_mps;
  t.q_WB = QuatFromEuler(0.0, alpha, 0.0);
  t.p_WB = Vec3(0.0, 0.0, -flight.pressure_altitude_m);
  t.v_WB = t.q_WB * Vec3(v * std::cos(alpha) * std::cos(beta), v * std::sin(beta),
                         v * std::sin(alpha) * std::cos(beta));
  t.true_airspeed_mps = v;
  t.alpha_rad = alpha;
  t.beta_rad = beta;
  t.pressure_altitude_m = flight.pressure_altitude_m;
  return in;
}

}  // namespace aar
