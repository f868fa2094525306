#include "node/input/aircraft_input.hpp"

#include <cmath>
#include <limits>

namespace aar::node {
namespace {

bool Finite(const Vec3& v) noexcept { return v.allFinite(); }

bool AllFinite(const AircraftSample& s) noexcept {
  return std::isfinite(s.sim_time_s) && Finite(s.p_WB) && Finite(s.v_WB) && Finite(s.a_WB) &&
         std::isfinite(s.q_WB.w()) && Finite(s.q_WB.vec()) && Finite(s.w_WB_B) &&
         std::isfinite(s.true_airspeed_mps) && std::isfinite(s.alpha_rad) &&
         std::isfinite(s.beta_rad) && std::isfinite(s.pressure_altitude_m);
}

bool InRange(const AircraftSample& s, const InputLimits& l) noexcept {
  return s.p_WB.cwiseAbs().maxCoeff() <= l.max_abs_position_m && s.v_WB.norm() <= l.max_speed_mps &&
         s.a_WB.norm() <= l.max_acceleration_mps2 && s.w_WB_B.norm() <= l.max_rate_radps &&
         s.true_airspeed_mps >= l.min_true_airspeed_mps &&
         s.true_airspeed_mps <= l.max_true_airspeed_mps && s.alpha_rad >= l.min_alpha_rad &&
         s.alpha_rad <= l.max_alpha_rad && std::abs(s.beta_rad) <= l.max_abs_beta_rad &&
         s.pressure_altitude_m >= l.min_altitude_m && s.pressure_altitude_m <= l.max_altitude_m;
}

}  // namespace

AircraftSample Extrapolate(const AircraftSample& s, double dt) noexcept {
  AircraftSample out = s;
  out.p_WB = s.p_WB + s.v_WB * dt + 0.5 * s.a_WB * dt * dt;
  out.v_WB = s.v_WB + s.a_WB * dt;
  const Vec3 rotation = s.w_WB_B * dt;  // body-fixed rotation vector over dt [rad]
  const double angle = rotation.norm();
  if (angle > 0.0) {
    out.q_WB = (s.q_WB * Quat(Eigen::AngleAxisd(angle, rotation / angle))).normalized();
  }
  out.sim_time_s = s.sim_time_s + dt;
  return out;
}

AircraftSample SampleFromKinematics(const AircraftKinematics& k, std::uint32_t id,
                                    AircraftRole role, double sim_time_s,
                                    std::uint64_t sequence) noexcept {
  AircraftSample s;
  static_cast<AircraftKinematics&>(s) = k;
  s.id = id;
  s.role = role;
  s.sim_time_s = sim_time_s;
  s.sequence = sequence;
  return s;
}

AircraftKinematics KinematicsOf(const AircraftSample& s) noexcept {
  return static_cast<const AircraftKinematics&>(s);
}

InputConditioner::InputConditioner(std::span<const TrackedAircraft> aircraft,
                                   const InputLimits& limits) noexcept
    : limits_(limits) {
  for (const TrackedAircraft& a : aircraft) {
    if (n_slots_ == kMaxTrackedAircraft) break;
    slots_[static_cast<std::size_t>(n_slots_++)].who = a;
  }
}

int InputConditioner::Find(std::uint32_t id) const noexcept {
  for (int i = 0; i < n_slots_; ++i) {
    if (slots_[static_cast<std::size_t>(i)].who.id == id) return i;
  }
  return -1;
}

InputConditioner::Decision InputConditioner::Decide(const AircraftSample& s) const noexcept {
  auto reject = [](RejectReason r) { return Decision{Verdict::kReject, r}; };
  if (!AllFinite(s)) return reject(RejectReason::kNonFinite);
  if (!InRange(s, limits_)) return reject(RejectReason::kOutOfRange);
  if (std::abs(s.q_WB.norm() - 1.0) > limits_.quaternion_norm_tol) {
    return reject(RejectReason::kBadQuaternion);
  }
  const int slot = Find(s.id);
  if (slot < 0) return reject(RejectReason::kUnknownId);
  const Slot& known = slots_[static_cast<std::size_t>(slot)];
  if (known.who.role != s.role) return reject(RejectReason::kBadRole);
  if (!known.has_sample) return Decision{Verdict::kAccept, RejectReason::kOther};
  const AircraftSample& last = known.latest;
  // the followed writer silent long enough: a host that starts over is taken as a restart
  const bool silent =
      static_cast<double>(s.received_ns - last.received_ns) * 1e-9 >= limits_.restart_silence_s;
  if (s.writer != last.writer) {
    return Decision{silent ? Verdict::kRestart : Verdict::kSecondWriter, RejectReason::kOther};
  }
  RejectReason problem = RejectReason::kOther;
  if (s.sequence <= last.sequence || s.sequence - last.sequence > limits_.max_sequence_jump) {
    problem = RejectReason::kDuplicateSequence;
  } else if (!(s.sim_time_s > last.sim_time_s) ||
             s.sim_time_s - last.sim_time_s > limits_.max_time_jump_s) {
    problem = RejectReason::kTimeNotMonotonic;
  } else {
    return Decision{Verdict::kAccept, RejectReason::kOther};
  }
  return silent ? Decision{Verdict::kRestart, RejectReason::kOther} : reject(problem);
}

int InputConditioner::Check(const AircraftSample& s) const noexcept {
  const Decision d = Decide(s);
  if (d.verdict == Verdict::kAccept || d.verdict == Verdict::kRestart) return -1;
  return static_cast<int>(d.reason);
}

bool InputConditioner::Offer(const AircraftSample& s) noexcept {
  const Decision d = Decide(s);
  if (d.verdict == Verdict::kSecondWriter) {
    ++second_writer_samples_;
    return false;
  }
  if (d.verdict == Verdict::kReject) {
    ++rejected_[static_cast<std::size_t>(d.reason)];
    return false;
  }
  if (d.verdict == Verdict::kRestart) ++restarts_;
  Slot& slot = slots_[static_cast<std::size_t>(Find(s.id))];
  slot.latest = s;
  // a quaternion already unit to rounding is kept as sent, so that a sample carrying exactly the
  // offline inputs reproduces them bit for bit
  constexpr double kUnitTol = 8.0 * std::numeric_limits<double>::epsilon();
  if (std::abs(s.q_WB.squaredNorm() - 1.0) > kUnitTol) slot.latest.q_WB.normalize();
  slot.has_sample = true;
  ++accepted_;
  return true;
}

const AircraftSample* InputConditioner::Latest(std::uint32_t id) const noexcept {
  const int slot = Find(id);
  if (slot < 0 || !slots_[static_cast<std::size_t>(slot)].has_sample) return nullptr;
  return &slots_[static_cast<std::size_t>(slot)].latest;
}

}  // namespace aar::node
