#include "node/input/aircraft_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/config.hpp"
#include "tests/support/alloc_counter.hpp"

namespace aar::node {
namespace {

constexpr std::uint32_t kTanker = 1;
constexpr std::uint32_t kReceiver = 2;
const std::vector<TrackedAircraft> kTracked = {{kTanker, AircraftRole::kTanker},
                                               {kReceiver, AircraftRole::kReceiver}};

AircraftSample Good(std::uint32_t id, std::uint64_t seq, double t) {
  AircraftSample s;
  s.id = id;
  s.role = id == kTanker ? AircraftRole::kTanker : AircraftRole::kReceiver;
  s.sequence = seq;
  s.sim_time_s = t;
  s.p_WB = Vec3(100.0, 20.0, -3048.0);
  s.v_WB = Vec3(110.0, 0.0, 0.0);
  s.true_airspeed_mps = 110.0;
  s.pressure_altitude_m = 3048.0;
  return s;
}

/// Expects `s` to be rejected for `reason` (after `before` was accepted, if given).
void ExpectRejected(const AircraftSample& s, RejectReason reason,
                    const AircraftSample* before = nullptr) {
  InputConditioner c(kTracked, {});
  if (before != nullptr) {
    ASSERT_TRUE(c.Offer(*before));
  }
  EXPECT_FALSE(c.Offer(s));
  EXPECT_EQ(c.rejected()[static_cast<std::size_t>(reason)], 1u);
}

TEST(InputConditioner, AcceptsAPlausibleSample) {
  InputConditioner c(kTracked, {});
  EXPECT_TRUE(c.Offer(Good(kTanker, 1, 0.0)));
  ASSERT_NE(c.Latest(kTanker), nullptr);
  EXPECT_EQ(c.Latest(kReceiver), nullptr);
  EXPECT_EQ(c.accepted(), 1u);
}

TEST(InputConditioner, RejectsNonFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto s = Good(kTanker, 1, 0.0);
  s.p_WB.x() = nan;
  ExpectRejected(s, RejectReason::kNonFinite);
  s = Good(kTanker, 1, 0.0);
  s.q_WB.w() = inf;
  ExpectRejected(s, RejectReason::kNonFinite);
  s = Good(kTanker, 1, 0.0);
  s.sim_time_s = nan;
  ExpectRejected(s, RejectReason::kNonFinite);
}

TEST(InputConditioner, RejectsAbsurdMagnitudes) {
  auto s = Good(kTanker, 1, 0.0);
  s.v_WB = Vec3(1e5, 0, 0);
  ExpectRejected(s, RejectReason::kOutOfRange);
  s = Good(kTanker, 1, 0.0);
  s.p_WB = Vec3(1e300, 0, 0);
  ExpectRejected(s, RejectReason::kOutOfRange);
  s = Good(kTanker, 1, 0.0);
  s.w_WB_B = Vec3(0, 100, 0);
  ExpectRejected(s, RejectReason::kOutOfRange);
  s = Good(kTanker, 1, 0.0);
  s.pressure_altitude_m = 1e6;
  ExpectRejected(s, RejectReason::kOutOfRange);
}

TEST(InputConditioner, RejectsANonUnitQuaternion) {
  auto s = Good(kTanker, 1, 0.0);
  s.q_WB = QuatFromWxyz(2.0, 0.0, 0.0, 0.0);
  ExpectRejected(s, RejectReason::kBadQuaternion);
}

TEST(InputConditioner, NormalisesANearlyUnitQuaternion) {
  InputConditioner c(kTracked, {});
  auto s = Good(kTanker, 1, 0.0);
  s.q_WB = QuatFromWxyz(1.001, 0.0, 0.0, 0.0);
  ASSERT_TRUE(c.Offer(s));
  constexpr double kUnitTol = 4 * std::numeric_limits<double>::epsilon();
  EXPECT_NEAR(c.Latest(kTanker)->q_WB.norm(), 1.0, kUnitTol);
}

TEST(InputConditioner, RejectsUnknownIdsAndWrongRoles) {
  ExpectRejected(Good(99, 1, 0.0), RejectReason::kUnknownId);
  auto s = Good(kTanker, 1, 0.0);
  s.role = AircraftRole::kReceiver;
  ExpectRejected(s, RejectReason::kBadRole);
}

TEST(InputConditioner, RejectsRepeatedSequenceAndTimeGoingBackwards) {
  const auto first = Good(kTanker, 5, 1.0);
  ExpectRejected(Good(kTanker, 5, 1.1), RejectReason::kDuplicateSequence, &first);
  ExpectRejected(Good(kTanker, 6, 0.9), RejectReason::kTimeNotMonotonic, &first);
  ExpectRejected(Good(kTanker, 6, 1.0), RejectReason::kTimeNotMonotonic, &first);
}

TEST(InputConditioner, ARejectedSampleLeavesTheLatestUntouched) {
  InputConditioner c(kTracked, {});
  ASSERT_TRUE(c.Offer(Good(kTanker, 1, 0.0)));
  auto bad = Good(kTanker, 2, 0.1);
  bad.v_WB.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(c.Offer(bad));
  EXPECT_EQ(c.Latest(kTanker)->sequence, 1u);
}

TEST(InputConditioner, OfferAllocatesNothing) {
  InputConditioner c(kTracked, {});
  test::AllocationCounter counter;
  for (std::uint64_t k = 1; k <= 10000; ++k)
    c.Offer(Good(kTanker, k, 0.01 * static_cast<double>(k)));
  EXPECT_EQ(counter.count(), 0u);
}

/// A tanker heaving 0.25 m at 1 Hz (1 g of vertical acceleration) while flying north at 110 m/s.
struct HeaveMotion {
  static constexpr double kAmplitude = 0.25;    // [m]
  static constexpr double kOmega = 2.0 * M_PI;  // [rad/s]
  [[nodiscard]] AircraftSample At(double t, std::uint64_t sequence, bool with_acceleration) const {
    AircraftSample s = Good(kTanker, sequence, t);
    s.p_WB = Vec3(110.0 * t, 0.0, -3048.0 + kAmplitude * std::sin(kOmega * t));
    s.v_WB = Vec3(110.0, 0.0, kAmplitude * kOmega * std::cos(kOmega * t));
    if (with_acceleration) s.a_WB = Acceleration(t);
    return s;
  }
  [[nodiscard]] static Vec3 Acceleration(double t) {
    return Vec3(0.0, 0.0, -kAmplitude * kOmega * kOmega * std::sin(kOmega * t));
  }
};

TEST(InputConditioner, DeadReckoningBetween50And60HzJitteredSamplesGivesTheMotionsAcceleration) {
  // host samples at 50 and 60 Hz, each taken up to 2 ms off its slot (stamped with its own time),
  // the node's frames at 100 Hz dead-reckoning the newest sample to the frame time
  constexpr double kJitter = 2e-3;   // [s]
  constexpr double kFrameDt = 0.01;  // [s]
  constexpr double kDuration = 5.0;  // [s]: five cycles
  const double snap = HeaveMotion::kAmplitude * std::pow(HeaveMotion::kOmega, 4);  // [m/s^4]
  const double jerk = HeaveMotion::kAmplitude * std::pow(HeaveMotion::kOmega, 3);  // [m/s^3]
  const HeaveMotion motion;
  for (const double rate : {50.0, 60.0}) {
    for (const bool host_sends_acceleration : {true, false}) {
      SCOPED_TRACE(std::to_string(rate) + (host_sends_acceleration ? " Hz, a sent" : " Hz, no a"));
      // every baseline h and age is at most one period plus twice the jitter
      const double h = 1.0 / rate + 2.0 * kJitter;
      // a sent: the jerk from two stamped accelerations is a'(t_k) - a''(xi) h / 2 and the age
      // adds a''(xi') age^2 / 2 (Lagrange remainders, |a''| <= snap): error <= snap h^2. No a
      // sent: the quadratic through three stamped velocities has the slope error
      // v'''(xi) h1 (h0 + h1) / 6 <= snap h^2 / 3 at its newest node, its curvature 2 f[t0,t1,t2]
      // = v''(eta) for an eta in [t0, t2], off by <= snap (h0 + h1) <= 2 snap h, carried over
      // the age, plus snap age^2 / 2: error <= snap h^2 (1/3 + 2 + 1/2)
      const double tolerance =
          host_sends_acceleration ? snap * h * h : snap * h * h * (1.0 / 3.0 + 2.0 + 0.5);
      InputConditioner c(kTracked, {});
      std::uint32_t lcg = 12345u;  // a fixed pseudo-random jitter (Numerical Recipes LCG)
      const auto jitter = [&lcg]() {
        lcg = 1664525u * lcg + 1013904223u;
        return kJitter * (2.0 * static_cast<double>(lcg) / 4294967296.0 - 1.0);
      };
      std::uint64_t sequence = 0;
      double next_sample = 1.0 / rate + jitter();
      double worst = 0.0, worst_held = 0.0;
      for (int f = 1; f * kFrameDt <= kDuration; ++f) {
        const double t_frame = f * kFrameDt;
        while (next_sample <= t_frame) {
          ASSERT_TRUE(c.Offer(motion.At(next_sample, ++sequence, host_sends_acceleration)));
          next_sample = static_cast<double>(sequence + 1) / rate + jitter();
        }
        if (sequence < 3) continue;  // the quadratic needs three samples
        const AircraftSample* latest = c.Latest(kTanker);
        const double age = t_frame - latest->sim_time_s;
        const Vec3 exact = HeaveMotion::Acceleration(t_frame);
        worst = std::max(worst, (c.Reckoned(kTanker, age).a_WB - exact).norm());
        if (host_sends_acceleration) {
          worst_held = std::max(worst_held, (Extrapolate(*latest, age).a_WB - exact).norm());
        }
      }
      std::printf(
          "[measured] %.0f Hz samples, %s: dead-reckoned acceleration off by %.3f m/s^2 at most "
          "(tolerance %.3f; amplitude %.2f; the sample's a held: %.3f, bound jerk h = %.3f)\n",
          rate, host_sends_acceleration ? "a sent" : "no a sent", worst, tolerance,
          HeaveMotion::kAmplitude * HeaveMotion::kOmega * HeaveMotion::kOmega, worst_held,
          jerk * h);
      EXPECT_LT(worst, tolerance);
    }
  }
}

TEST(InputConditioner, AJumpInTheVelocityIsNotCarriedOnOverTheAge) {
  // samples at 100 Hz, no acceleration sent, the speed stepping from 110 to 108.5 m/s at one
  // sample (a scenario's probe stopping at a waypoint): the quadratic through the velocities
  // would make -225 m/s^2 and -1.5e4 m/s^3 of it, 1.3 m/s of speed within 5 ms; beyond the
  // limits, the reckoning keeps the sample's velocity (RVW) until the steps are smooth again
  constexpr double kDt = 0.01;    // [s]
  constexpr double kAge = 0.005;  // [s]
  InputConditioner c(kTracked, {});
  double x = 0.0;
  for (std::uint64_t k = 1; k <= 8; ++k) {
    const double t = kDt * static_cast<double>(k);
    const double v = k < 4 ? 110.0 : 108.5;
    AircraftSample s = Good(kTanker, k, t);
    s.p_WB = Vec3(x, 0.0, -3048.0);
    s.v_WB = Vec3(v, 0.0, 0.0);
    s.a_WB = Vec3::Zero();
    ASSERT_TRUE(c.Offer(s));
    x += v * kDt;
    const Vec3 reckoned = c.Reckoned(kTanker, kAge).v_WB;
    // exact: the velocity is constant on either side of the step
    EXPECT_EQ(reckoned, s.v_WB) << "sample " << k;
    EXPECT_EQ(c.Rates(kTanker).j_WB, Vec3::Zero()) << "sample " << k;
  }
  // a jerk within the limit is still carried on
  InputLimits limits;
  EXPECT_GT(limits.max_jerk_mps3, HeaveMotion::kAmplitude * std::pow(HeaveMotion::kOmega, 3));
}

TEST(InputConditioner, RatesNeedUsableBaselines) {
  // two samples 0.5 ms apart (a burst) and two 0.5 s apart (samples lost): no rate is made of
  // them, the sample's own acceleration is carried as RVW does
  const HeaveMotion motion;
  for (const double gap : {0.5 * kMinBaseline_s, 2.5 * kMaxBaseline_s}) {
    InputConditioner c(kTracked, {});
    ASSERT_TRUE(c.Offer(motion.At(1.0, 1, true)));
    ASSERT_TRUE(c.Offer(motion.At(1.0 + gap, 2, true)));
    EXPECT_EQ(c.Rates(kTanker).j_WB, Vec3::Zero()) << gap;
    EXPECT_EQ(c.Rates(kTanker).a_WB, HeaveMotion::Acceleration(1.0 + gap)) << gap;
  }
  // a sample at the frame time is used exactly as sent
  InputConditioner c(kTracked, {});
  for (std::uint64_t k = 1; k <= 3; ++k)
    ASSERT_TRUE(c.Offer(motion.At(0.02 * static_cast<double>(k), k, false)));
  const AircraftSample same = c.Reckoned(kTanker, 0.0);
  EXPECT_EQ(same.a_WB, Vec3::Zero());
  EXPECT_EQ(same.p_WB, c.Latest(kTanker)->p_WB);
}

TEST(Extrapolate, IsExactForConstantAcceleration) {
  auto s = Good(kTanker, 1, 2.0);
  s.a_WB = Vec3(0.5, -1.0, 0.2);
  const double dt = 0.3;
  const AircraftSample e = Extrapolate(s, dt);
  const Vec3 expected = s.p_WB + s.v_WB * dt + 0.5 * s.a_WB * dt * dt;
  constexpr double kRoundOff = 1e-12;  // [m], a few ulps of 3 km
  EXPECT_NEAR((e.p_WB - expected).norm(), 0.0, kRoundOff);
  EXPECT_NEAR((e.v_WB - (s.v_WB + s.a_WB * dt)).norm(), 0.0, kRoundOff);
  EXPECT_DOUBLE_EQ(e.sim_time_s, 2.3);
}

TEST(Extrapolate, RotatesAtTheBodyRate) {
  // a steady 3 deg/s turn about body z from level: heading after 2 s is 6 deg
  auto s = Good(kTanker, 1, 0.0);
  s.w_WB_B = Vec3(0.0, 0.0, 3.0 * M_PI / 180.0);
  const AircraftSample e = Extrapolate(s, 2.0);
  const Vec3 nose = e.q_WB * Vec3::UnitX();
  constexpr double kAngleTol = 1e-12;  // [rad], exact rotation composition
  EXPECT_NEAR(std::atan2(nose.y(), nose.x()), 6.0 * M_PI / 180.0, kAngleTol);
}

}  // namespace
}  // namespace aar::node

namespace aar::node {
namespace {

TEST(Kinematics, RoundTripThroughASampleKeepsEveryField) {
  AircraftSample s = Good(kTanker, 4, 1.5);
  s.a_WB = Vec3(0.1, 0.2, 0.3);
  s.w_WB_B = Vec3(0.01, -0.02, 0.03);
  s.q_WB = Quat(0.9, 0.1, -0.3, 0.2).normalized();
  const AircraftSample back =
      SampleFromKinematics(KinematicsOf(s), s.id, s.role, s.sim_time_s, s.sequence);
  EXPECT_EQ(back.p_WB, s.p_WB);
  EXPECT_EQ(back.v_WB, s.v_WB);
  EXPECT_EQ(back.a_WB, s.a_WB);
  EXPECT_EQ(back.q_WB.coeffs(), s.q_WB.coeffs());
  EXPECT_EQ(back.w_WB_B, s.w_WB_B);
  EXPECT_EQ(back.true_airspeed_mps, s.true_airspeed_mps);
  EXPECT_EQ(back.alpha_rad, s.alpha_rad);
  EXPECT_EQ(back.beta_rad, s.beta_rad);
  EXPECT_EQ(back.pressure_altitude_m, s.pressure_altitude_m);
  EXPECT_EQ(back.sim_time_s, s.sim_time_s);
  EXPECT_EQ(back.sequence, s.sequence);
}

TEST(InputConditioner, KeepsAUnitQuaternionBitForBit) {
  // a quaternion unit to rounding is stored as sent (lock-step runs reproduce offline inputs)
  const std::array<TrackedAircraft, 1> tracked{TrackedAircraft{kTanker, AircraftRole::kTanker}};
  InputConditioner c(tracked, InputLimits{});
  AircraftSample s = Good(kTanker, 1, 0.0);
  s.q_WB = Quat(Eigen::AngleAxisd(0.3, Vec3(1.0, 2.0, 3.0).normalized()));
  ASSERT_TRUE(c.Offer(s));
  EXPECT_EQ(c.Latest(kTanker)->q_WB.coeffs(), s.q_WB.coeffs());
  // one far from unit (but within quaternion_norm_tol) is normalised
  s = Good(kTanker, 2, 0.1);
  s.q_WB = Quat(1.005, 0.0, 0.0, 0.0);
  ASSERT_TRUE(c.Offer(s));
  EXPECT_EQ(c.Latest(kTanker)->q_WB.w(), 1.0);
}

constexpr std::int64_t kNsPerS = 1'000'000'000;

// The air data of the model's envelope: the configuration's flight ranges.
TEST(InputConditioner, RejectsAirDataOutsideTheEnvelopeTheModelCanBeLinearisedFor) {
  const InputLimits limits;
  for (const double tas : {0.0, 10.0, 350.0, 399.0}) {
    auto s = Good(kTanker, 1, 0.0);
    s.true_airspeed_mps = tas;
    ExpectRejected(s, RejectReason::kOutOfRange);
  }
  for (const double alpha : {-0.5, 0.5, 1.19}) {
    auto s = Good(kTanker, 1, 0.0);
    s.alpha_rad = alpha;
    ExpectRejected(s, RejectReason::kOutOfRange);
  }
  auto s = Good(kTanker, 1, 0.0);
  s.beta_rad = 0.6;  // 34 deg
  ExpectRejected(s, RejectReason::kOutOfRange);
  InputConditioner c(kTracked, limits);
  s = Good(kTanker, 1, 0.0);
  s.true_airspeed_mps = limits.min_true_airspeed_mps;
  s.alpha_rad = limits.max_alpha_rad;
  s.beta_rad = -limits.max_abs_beta_rad;
  EXPECT_TRUE(c.Offer(s)) << "the envelope's edges are inside";
}

// The envelope is the configuration's flight range: the same bounds, key by key.
TEST(InputLimits, TheAirDataEnvelopeIsTheConfigurationsFlightRange) {
  const InputLimits l;
  struct Bound {
    const char* key;
    double lo, hi;  // in the key's unit
  };
  for (const Bound& b : std::initializer_list<Bound>{
           {"flight.true_airspeed_mps", l.min_true_airspeed_mps, l.max_true_airspeed_mps},
           {"flight.angle_of_attack_deg", l.min_alpha_rad / kDegToRad, l.max_alpha_rad / kDegToRad},
           {"flight.sideslip_deg", -l.max_abs_beta_rad / kDegToRad, l.max_abs_beta_rad / kDegToRad},
           {"flight.altitude_m", l.min_altitude_m, l.max_altitude_m}}) {
    // printed to 15 digits, a degree bound comes back to the schema's whole number
    auto text = [](double v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.15g", v);
      return std::string(buf);
    };
    Config c;
    EXPECT_NO_THROW(SetConfigValue(c, b.key, text(b.lo), "test")) << b.key;
    EXPECT_NO_THROW(SetConfigValue(c, b.key, text(b.hi), "test")) << b.key;
    EXPECT_THROW(SetConfigValue(c, b.key, text(b.lo - 1e-6 * (1.0 + std::abs(b.lo))), "test"),
                 ConfigError)
        << b.key;
    EXPECT_THROW(SetConfigValue(c, b.key, text(b.hi + 1e-6 * (1.0 + std::abs(b.hi))), "test"),
                 ConfigError)
        << b.key;
  }
}

TEST(InputConditioner, ASequenceOrTimeFarAheadCannotLockOutTheHost) {
  InputConditioner c(kTracked, {});
  ASSERT_TRUE(c.Offer(Good(kTanker, 1, 0.0)));
  auto far = Good(kTanker, std::numeric_limits<std::uint64_t>::max() - 10, 0.01);
  EXPECT_FALSE(c.Offer(far));
  far = Good(kTanker, 2, 1e6);
  EXPECT_FALSE(c.Offer(far));
  EXPECT_EQ(c.rejected()[static_cast<std::size_t>(RejectReason::kDuplicateSequence)], 1u);
  EXPECT_EQ(c.rejected()[static_cast<std::size_t>(RejectReason::kTimeNotMonotonic)], 1u);
  // the real host goes on
  for (std::uint64_t k = 2; k < 10; ++k) {
    EXPECT_TRUE(c.Offer(Good(kTanker, k, 0.01 * static_cast<double>(k)))) << k;
  }
  // lost samples within the bounds are no jump
  const InputLimits limits;
  EXPECT_TRUE(
      c.Offer(Good(kTanker, 9 + limits.max_sequence_jump, 0.09 + 0.5 * limits.max_time_jump_s)));
}

TEST(InputConditioner, AcceptsAHostRestartAfterSilenceAndNotBefore) {
  InputLimits limits;
  limits.restart_silence_s = 0.5;
  InputConditioner c(kTracked, limits);
  auto s = Good(kTanker, 1000, 500.0);
  s.received_ns = 10 * kNsPerS;
  ASSERT_TRUE(c.Offer(s));
  // the same writer starting over at once: rejected
  auto again = Good(kTanker, 1, 0.0);
  again.received_ns = s.received_ns + kNsPerS / 10;
  EXPECT_FALSE(c.Offer(again));
  // after a silence longer than restart_silence_s: a restart, taken
  again.received_ns = s.received_ns + kNsPerS;
  EXPECT_TRUE(c.Offer(again));
  EXPECT_EQ(c.restarts(), 1u);
  EXPECT_EQ(c.Latest(kTanker)->sequence, 1u);
  // and a new writer after silence: a restart too
  auto fresh = Good(kTanker, 1, 0.0);
  fresh.writer[0] = 0x42;
  fresh.received_ns = again.received_ns + 2 * kNsPerS;
  EXPECT_TRUE(c.Offer(fresh));
  EXPECT_EQ(c.restarts(), 2u);
}

TEST(InputConditioner, ASecondWriterOnTheSameIdIsCountedAndNotFollowed) {
  InputConditioner c(kTracked, {});
  auto host = Good(kTanker, 1, 0.0);
  host.writer[0] = 1;
  host.received_ns = kNsPerS;
  ASSERT_TRUE(c.Offer(host));
  for (int k = 0; k < 5; ++k) {
    auto intruder = Good(kTanker, 1'000'000 + static_cast<std::uint64_t>(k), 100.0 + k);
    intruder.writer[0] = 2;
    intruder.received_ns = host.received_ns + (k + 1) * kNsPerS / 100;
    EXPECT_FALSE(c.Offer(intruder));
    host.sequence += 1;
    host.sim_time_s += 0.01;
    host.received_ns = intruder.received_ns;
    EXPECT_TRUE(c.Offer(host));
  }
  EXPECT_EQ(c.second_writer_samples(), 5u);
  EXPECT_EQ(c.Latest(kTanker)->writer[0], 1);
  EXPECT_EQ(c.restarts(), 0u);
}

TEST(InputConditioner, RejectsARoleOutsideTheEnum) {
  auto s = Good(kTanker, 1, 0.0);
  s.role = AircraftRole::kUnknown;
  ExpectRejected(s, RejectReason::kBadRole);
}

}  // namespace
}  // namespace aar::node
