#pragma once
/// \file
/// Input conditioning of aircraft states (DESIGN.md §5): every sample is validated (finite, in
/// range, air data inside the envelope the model can be linearised for, unit attitude, known id
/// and role, sequence and time increasing per aircraft by a bounded step); bad samples are
/// rejected and counted by reason. Per aircraft the conditioner follows one writer (DDS writer
/// GUID): samples of another writer on the same id are counted, not used, while the followed one
/// is alive; a host restart is accepted deliberately (a new writer, or the followed writer's
/// sequence or time starting over, after the followed writer has been silent for
/// InputLimits::restart_silence_s). Accepted states are dead-reckoned to the frame time
/// (IEEE 1278.1 DIS dead-reckoning algorithm RVW: second-order position, attitude rotated at the
/// body rate), with the acceleration carried on at a rate of change estimated from the samples'
/// own time stamps (sim_time_s), never from frame or reception times: the jerk from two
/// successive accelerations, or, for a host that has never sent a non-zero a_WB, acceleration and
/// jerk from the quadratic through the last three velocities (Kinematics). A baseline shorter
/// than kMinBaseline_s or longer than kMaxBaseline_s gives no rate (RVW as it is), so a burst of
/// samples bunched by jitter cannot amplify rounding, and neither does a rate beyond the
/// InputLimits (a velocity that jumps, as at a scenario's waypoint). Nothing a remote participant
/// sends can make the returned state non-finite. Offer() and Extrapolate() are real-time safe (no
/// allocation, noexcept).

#include <array>
#include <cstdint>
#include <span>

#include "core/common/frames.hpp"
#include "core/common/units.hpp"
#include "core/sim/sim_io.hpp"

namespace aar::node {

/// Role of an aircraft (kUnknown: a value outside aar::AircraftRole, always rejected).
enum class AircraftRole { kTanker, kReceiver, kUnknown };

/// A DDS writer's GUID (all zero: not known) [-].
using WriterGuid = std::array<std::uint8_t, 16>;

/// An aircraft state as received: the simulator's kinematics (core/sim/sim_io.hpp, SI and the
/// frames of DESIGN.md §3) plus the stamps that identify and order the sample.
struct AircraftSample : AircraftKinematics {
  std::uint32_t id = 0;                       ///< aircraft id (DDS key) [-]
  AircraftRole role = AircraftRole::kTanker;  ///< claimed role [-]
  double sim_time_s = 0.0;                    ///< host simulation time of the state [s]
  std::uint64_t sequence = 0;                 ///< per-aircraft sample counter [-]
  std::int64_t source_time_ns = 0;            ///< DDS source timestamp [ns since epoch]
  std::int64_t received_ns = 0;               ///< local CLOCK_MONOTONIC time of reception [ns]
  WriterGuid writer{};                        ///< the DDS writer that sent it
};

/// Why a sample was rejected (same order as aar::RejectReason of the IDL).
enum class RejectReason : int {
  kNonFinite = 0,      ///< a NaN or infinity in any field
  kOutOfRange,         ///< a magnitude beyond InputLimits
  kTimeNotMonotonic,   ///< sim_time_s not increasing, or jumping ahead, for this aircraft
  kDuplicateSequence,  ///< sequence not increasing, or jumping ahead, for this aircraft
  kUnknownId,          ///< an id this node does not track
  kBadRole,            ///< role differs from the id's configured role
  kBadQuaternion,      ///< attitude quaternion far from unit norm
  kOther,              ///< anything else
};

/// Number of RejectReason values.
inline constexpr int kRejectReasonCount = 8;

/// Plausibility limits of an aircraft state. The air data's bounds are the configuration's
/// ranges of the flight condition (flight.* in core/config/config.cpp): the envelope inside
/// which the node can build a linearisation; the hose model is never fed a flight condition it
/// could not have been linearised for.
struct InputLimits {
  double max_abs_position_m = 5.0e6;     ///< |p_WB| components, within a local tangent plane [m]
  double max_speed_mps = 400.0;          ///< |v_WB| [m/s]
  double max_acceleration_mps2 = 150.0;  ///< |a_WB|, about 15 g [m/s^2]
  /// Largest rate of change of the acceleration that dead reckoning carries on [m/s^3]: about
  /// 100 g/s, ten times a fighter's fastest pull-up. A rate estimated beyond this (or an
  /// acceleration beyond max_acceleration_mps2) is a jump in the velocity, no motion an aircraft
  /// flies, and is not carried on (RVW with the sample's own acceleration).
  double max_jerk_mps3 = 1000.0;
  double max_rate_radps = 6.0;                 ///< |w_WB_B| [rad/s]
  double min_true_airspeed_mps = 20.0;         ///< TAS, flight.true_airspeed_mps >= 20 [m/s]
  double max_true_airspeed_mps = 340.0;        ///< TAS, flight.true_airspeed_mps <= 340 [m/s]
  double min_alpha_rad = -10.0 * kDegToRad;    ///< flight.angle_of_attack_deg [rad]
  double max_alpha_rad = 20.0 * kDegToRad;     ///< [rad]
  double max_abs_beta_rad = 30.0 * kDegToRad;  ///< |flight.sideslip_deg| [rad]
  double min_altitude_m = -500.0;              ///< pressure altitude, flight.altitude_m [m]
  double max_altitude_m = 20000.0;             ///< pressure altitude [m]
  double quaternion_norm_tol = 1e-2;           ///< | |q| - 1 | accepted (then normalised) [-]
  /// Largest step of the sequence number between two accepted samples of one writer [-]: 10 s
  /// of samples lost at 1 kHz.
  std::uint64_t max_sequence_jump = 10000;
  /// Largest step of sim_time_s between two accepted samples of one writer [s].
  double max_time_jump_s = 10.0;
  /// Silence of the followed writer after which a restart is accepted [s] (the node's
  /// node.input_timeout_s: the node is holding by then).
  double restart_silence_s = 0.5;
};

/// An aircraft the node tracks.
struct TrackedAircraft {
  std::uint32_t id = 0;                       ///< its id
  AircraftRole role = AircraftRole::kTanker;  ///< its role
};

/// Largest number of tracked aircraft (tanker plus receivers).
inline constexpr int kMaxTrackedAircraft = 9;

/// Dead-reckons `s` by `dt` [s] (DIS RVW): p + v dt + a dt^2/2, v + a dt, a, and the attitude
/// rotated by the body rate, q exp(w dt / 2). Real-time safe.
AircraftSample Extrapolate(const AircraftSample& s, double dt) noexcept;

/// Dead-reckons `s` by `dt` [s] with the acceleration `a_WB` [m/s^2] changing at `j_WB`
/// [m/s^3]: p + v dt + a dt^2/2 + j dt^3/6, v + a dt + j dt^2/2, a + j dt, the attitude as
/// Extrapolate. Real-time safe.
AircraftSample Extrapolate(const AircraftSample& s, const Vec3& a_WB, const Vec3& j_WB,
                           double dt) noexcept;

/// Shortest sample-time baseline a rate is estimated over [s] (a 1 kHz host's period).
inline constexpr double kMinBaseline_s = 1e-3;
/// Longest [s]: beyond it (samples lost) the motion is not carried on at an old rate.
inline constexpr double kMaxBaseline_s = 0.2;

/// Acceleration and its rate at an accepted sample, estimated from the stamped samples.
struct SampleRates {
  Vec3 a_WB = Vec3::Zero();  ///< acceleration at the sample's time [m/s^2]
  Vec3 j_WB = Vec3::Zero();  ///< its rate of change [m/s^3]
};

/// An aircraft's kinematics at `sim_time_s` [s] as a sample of aircraft `id`. Real-time safe.
AircraftSample SampleFromKinematics(const AircraftKinematics& k, std::uint32_t id,
                                    AircraftRole role, double sim_time_s,
                                    std::uint64_t sequence) noexcept;

/// The simulator's view of a sample (the stamps are dropped). Real-time safe.
AircraftKinematics KinematicsOf(const AircraftSample& s) noexcept;

/// Validates samples and keeps the latest accepted one per tracked aircraft.
class InputConditioner {
 public:
  /// Tracks `aircraft` (at most kMaxTrackedAircraft; extra entries are ignored).
  InputConditioner(std::span<const TrackedAircraft> aircraft, const InputLimits& limits) noexcept;

  /// Validates `s`; stores it (attitude normalised unless unit to within 8 eps) and returns true
  /// when accepted, otherwise
  /// counts the reason and returns false. Real-time safe.
  bool Offer(const AircraftSample& s) noexcept;

  /// The latest accepted sample of `id`, or nullptr if none yet. Real-time safe.
  [[nodiscard]] const AircraftSample* Latest(std::uint32_t id) const noexcept;
  /// The latest accepted sample of `id` dead-reckoned by `dt` [s] with its estimated rates (see
  /// the file comment); exactly the sample when dt == 0 (lock-step stays bit-identical). `id`
  /// must have a sample (Latest() != nullptr). Real-time safe.
  [[nodiscard]] AircraftSample Reckoned(std::uint32_t id, double dt) const noexcept;
  /// The rates estimated at the latest sample of `id` (zero before a sample). Real-time safe.
  [[nodiscard]] SampleRates Rates(std::uint32_t id) const noexcept;

  /// Rejected samples per reason, indexed by RejectReason [-].
  [[nodiscard]] const std::array<std::uint64_t, kRejectReasonCount>& rejected() const noexcept {
    return rejected_;
  }
  /// Accepted samples [-].
  [[nodiscard]] std::uint64_t accepted() const noexcept { return accepted_; }
  /// Samples on a tracked id from a writer other than the followed one, while that one was
  /// alive: a second host on the same aircraft id (neither accepted nor rejected) [-].
  [[nodiscard]] std::uint64_t second_writer_samples() const noexcept {
    return second_writer_samples_;
  }
  /// Host restarts accepted (a new writer, or a start-over of the followed one, after silence)
  /// [-].
  [[nodiscard]] std::uint64_t restarts() const noexcept { return restarts_; }

  /// The reason `s` would be rejected for, or -1 if it would be accepted (no state change); a
  /// second writer's sample gives kOther.
  [[nodiscard]] int Check(const AircraftSample& s) const noexcept;

 private:
  struct Slot {
    TrackedAircraft who;
    bool has_sample = false;
    AircraftSample latest;
    // the two samples before it of the same writer (times and velocities), how many there are,
    // whether that host sends accelerations, and the rates at the latest
    std::array<double, 2> t_before{};
    std::array<Vec3, 2> v_before{};
    int before = 0;
    bool host_acceleration = false;
    SampleRates rates;
  };
  void UpdateRates(Slot& slot, const AircraftSample& previous, bool continued) const noexcept;
  enum class Verdict { kAccept, kRestart, kReject, kSecondWriter };
  struct Decision {
    Verdict verdict = Verdict::kReject;
    RejectReason reason = RejectReason::kOther;
  };
  [[nodiscard]] int Find(std::uint32_t id) const noexcept;
  [[nodiscard]] Decision Decide(const AircraftSample& s) const noexcept;

  InputLimits limits_;
  std::array<Slot, kMaxTrackedAircraft> slots_{};
  int n_slots_ = 0;
  std::array<std::uint64_t, kRejectReasonCount> rejected_{};
  std::uint64_t accepted_ = 0;
  std::uint64_t second_writer_samples_ = 0;
  std::uint64_t restarts_ = 0;
};

}  // namespace aar::node
