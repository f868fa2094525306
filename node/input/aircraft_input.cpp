#include "node/input/aircraft_input.hpp"

#include <algorithm>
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

AircraftSample Extrapolate(const AircraftSample& s, const Vec3& a_WB, const Vec3& j_WB,
                           double dt) noexcept {
  AircraftSample out = Extrapolate(s, dt);
  out.p_WB = s.p_WB + s.v_WB * dt + (0.5 * a_WB + j_WB * (dt / 6.0)) * dt * dt;
  out.v_WB = s.v_WB + (a_WB + 0.5 * j_WB * dt) * dt;
  out.a_WB = a_WB + j_WB * dt;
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
  const AircraftSample previous = slot.latest;
  const bool continued = slot.has_sample && d.verdict == Verdict::kAccept;
  slot.latest = s;
  UpdateRates(slot, previous, continued);
  // a quaternion already unit to rounding is kept as sent, so that a sample carrying exactly the
  // offline inputs reproduces them bit for bit
  constexpr double kUnitTol = 8.0 * std::numeric_limits<double>::epsilon();
  if (std::abs(s.q_WB.squaredNorm() - 1.0) > kUnitTol) slot.latest.q_WB.normalize();
  slot.has_sample = true;
  ++accepted_;
  return true;
}

void InputConditioner::UpdateRates(Slot& slot, const AircraftSample& previous,
                                   bool continued) const noexcept {
  const AircraftSample& s = slot.latest;
  if (continued) {
    slot.t_before[1] = slot.t_before[0];
    slot.v_before[1] = slot.v_before[0];
    slot.t_before[0] = previous.sim_time_s;
    slot.v_before[0] = previous.v_WB;
    slot.before = std::min(slot.before + 1, 2);
  } else {
    slot.before = 0;
    slot.host_acceleration = false;
  }
  if (s.a_WB != Vec3::Zero()) slot.host_acceleration = true;
  const auto usable = [](double h) { return h >= kMinBaseline_s && h <= kMaxBaseline_s; };
  SampleRates r;
  r.a_WB = s.a_WB;
  const double h1 = slot.before >= 1 ? s.sim_time_s - slot.t_before[0] : 0.0;
  if (slot.before >= 1 && usable(h1)) {
    if (slot.host_acceleration) {
      // the host's accelerations, differenced over their own stamps
      r.j_WB = (s.a_WB - previous.a_WB) / h1;
    } else {
      // the quadratic through the last three velocities (Newton's divided differences), its
      // slope and curvature at the newest: exact for a constant jerk
      const Vec3 f12 = (s.v_WB - slot.v_before[0]) / h1;
      r.a_WB = f12;
      const double h0 = slot.before >= 2 ? slot.t_before[0] - slot.t_before[1] : 0.0;
      const double span = h0 + h1;
      if (slot.before >= 2 && usable(h0) && span <= kMaxBaseline_s) {
        const Vec3 f01 = (slot.v_before[0] - slot.v_before[1]) / h0;
        const Vec3 f012 = (f12 - f01) / span;
        r.a_WB = f12 + f012 * h1;
        r.j_WB = 2.0 * f012;
      }
    }
  }
  // a jump in the velocity (or in the host's acceleration) is not carried on over the age
  if (!(r.a_WB.norm() <= limits_.max_acceleration_mps2) ||
      !(r.j_WB.norm() <= limits_.max_jerk_mps3)) {
    r.a_WB = s.a_WB;
    r.j_WB = Vec3::Zero();
  }
  slot.rates = r;
}

AircraftSample InputConditioner::Reckoned(std::uint32_t id, double dt) const noexcept {
  const Slot& slot = slots_[static_cast<std::size_t>(Find(id))];
  // a sample taken exactly at the frame time is used as is (lock-step runs stay bit-identical)
  if (dt == 0.0) return slot.latest;
  return Extrapolate(slot.latest, slot.rates.a_WB, slot.rates.j_WB, dt);
}

SampleRates InputConditioner::Rates(std::uint32_t id) const noexcept {
  const int i = Find(id);
  return i < 0 ? SampleRates{} : slots_[static_cast<std::size_t>(i)].rates;
}

const AircraftSample* InputConditioner::Latest(std::uint32_t id) const noexcept {
  const int slot = Find(id);
  if (slot < 0 || !slots_[static_cast<std::size_t>(slot)].has_sample) return nullptr;
  return &slots_[static_cast<std::size_t>(slot)].latest;
}

}  // namespace aar::node
