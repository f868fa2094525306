#include "core/sim/scenario.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "core/common/format.hpp"
#include "core/common/units.hpp"
#include "core/sim/flight_envelope.hpp"

namespace aar {
namespace {

/// Node spacing of the roll-phase position tables [s]. The cubic Hermite error is
/// h^4/384 max|p''''|; at the steepest turn allowed (60 deg at 20 m/s, psi_dot = 0.85 rad/s)
/// |p''''| <= V psi_dot^3 ~ 12 m/s^4, so the error stays below 1e-9 m.
constexpr double kRollTableStep = 0.01;
/// Fewest intervals of a roll table [-].
constexpr int kMinRollIntervals = 16;
/// Largest longitudinal acceleration of a speed change [m/s^2]: a C-130's thrust-to-weight ratio
/// at full power is about 0.3 (4 x 2.5 MW x 0.85 / 110 m/s against 60 t), i.e. 3 m/s^2.
constexpr double kMaxSpeedChangeAcceleration = 3.0;
/// Largest heave acceleration of a gust pulse [m/s^2]: a transport's gust load factor increment
/// stays within about +-1 g.
constexpr double kMaxHeaveAcceleration = kStandardGravity;
/// Largest acceleration of a heave, sway or lateral offset [m/s^2]: a transport's limit
/// manoeuvring load factor is 2.5 (CS 25.337), 1.5 g above level flight.
constexpr double kMaxExcursionAcceleration = 1.5 * kStandardGravity;
/// Highest heave or sway frequency [Hz]: five samples a cycle at the 50 Hz of the slowest host.
constexpr double kMaxExcursionFrequency = 10.0;
/// Largest heave or sway amplitude and lateral offset [m].
constexpr double kMaxExcursion = 50.0;
/// Samples of an envelope's rise where its peak acceleration is sought [-].
constexpr int kEnvelopeSamples = 512;

/// Gauss-Legendre nodes on [0, 1] and weights (5 points, exact to degree 9).
constexpr std::array<double, 5> kGaussNodes = {0.0469100770306680, 0.2307653449471585, 0.5,
                                               0.7692346550528415, 0.9530899229693320};
constexpr std::array<double, 5> kGaussWeights = {0.1184634425280945, 0.2393143352496833,
                                                 0.2844444444444444, 0.2393143352496833,
                                                 0.1184634425280945};

/// Where a turn is and what it does at a time.
struct BankHistory {
  double bank_rad = 0.0;           ///< phi
  double bank_rate_radps = 0.0;    ///< phi_dot
  double bank_accel_radps2 = 0.0;  ///< phi_ddot (between the profile's breakpoints)
  double heading_rad = 0.0;        ///< psi
};

/// Kinematics of the tanker at one time: reference point and the angles its attitude is built of.
struct TankerMotion {
  Vec3 p_W = Vec3::Zero();     ///< reference point [m]
  Vec3 v_W = Vec3::Zero();     ///< velocity [m/s]
  Vec3 a_W = Vec3::Zero();     ///< acceleration [m/s^2]
  double heading_rad = 0.0;    ///< track heading psi [rad]
  double heading_rate = 0.0;   ///< psi_dot [rad/s]
  double heading_accel = 0.0;  ///< psi_ddot [rad/s^2]
  double bank_rad = 0.0;       ///< wind-axis bank phi [rad]
  double bank_rate = 0.0;      ///< phi_dot [rad/s]
  double bank_accel = 0.0;     ///< phi_ddot [rad/s^2]
  double airspeed_mps = 0.0;   ///< true airspeed V [m/s]
  bool still_air = false;      ///< air data from the velocity (heave, sway, lateral offset)
};

Vec3 Horizontal(double heading_rad) { return {std::cos(heading_rad), std::sin(heading_rad), 0.0}; }

/// True when the turn's roll phases follow a trapezoidal rate profile.
bool Ramped(const TankerSegment& s) { return s.roll_accel_radps2 > 0.0; }

/// The trapezoidal (or triangular) roll-rate profile of a ramped roll phase: |phi_dot| rises at
/// the acceleration a for t_ramp, holds the peak rate for t_hold, falls at a for t_ramp.
struct RollProfile {
  double accel = 0.0;      ///< a [rad/s^2]
  double t_ramp = 0.0;     ///< length of each ramp [s]
  double t_hold = 0.0;     ///< length of the constant-rate part [s]
  double peak_rate = 0.0;  ///< a t_ramp: r, or sqrt(a |bank|) for a triangle [rad/s]
  double bank = 0.0;       ///< |bank| [rad]
  double total = 0.0;      ///< 2 t_ramp + t_hold [s]
};

RollProfile Profile(const TankerSegment& s) {
  RollProfile p;
  p.accel = s.roll_accel_radps2;
  p.bank = std::abs(s.bank_rad);
  const double r = s.roll_rate_radps;
  if (r * r / p.accel <= p.bank) {
    p.t_ramp = r / p.accel;
    p.t_hold = (p.bank - r * r / p.accel) / r;
    p.peak_rate = r;
  } else {
    p.t_ramp = std::sqrt(p.bank / p.accel);
    p.peak_rate = p.accel * p.t_ramp;
  }
  p.total = 2.0 * p.t_ramp + p.t_hold;
  return p;
}

/// |phi| rolled since the start of a ramped roll phase u [s] into it, with its first two
/// derivatives: a u^2/2, then the peak rate, then |bank| - a (T - u)^2/2.
BankHistory ProfileAt(const RollProfile& p, double u) {
  BankHistory b;
  if (u < p.t_ramp) {
    b.bank_rad = 0.5 * p.accel * u * u;
    b.bank_rate_radps = p.accel * u;
    b.bank_accel_radps2 = p.accel;
  } else if (u < p.t_ramp + p.t_hold) {
    b.bank_rad = 0.5 * p.accel * p.t_ramp * p.t_ramp + p.peak_rate * (u - p.t_ramp);
    b.bank_rate_radps = p.peak_rate;
  } else {
    const double w = std::max(0.0, p.total - u);
    b.bank_rad = p.bank - 0.5 * p.accel * w * w;
    b.bank_rate_radps = p.accel * w;
    b.bank_accel_radps2 = -p.accel;
  }
  return b;
}

/// Length of a turn's roll-in (and of its roll-out) [s].
double RollTime(const TankerSegment& s) {
  if (Ramped(s)) return Profile(s).total;
  return std::abs(s.bank_rad) / s.roll_rate_radps;
}

/// Heading change since the start of a roll phase, u [s] into it. Roll-in: phi = sgn r u, so
/// psi_dot = (g/V) tan(phi) integrates to -sgn g/(V r) ln cos(r u). Roll-out from |phi| = c:
/// phi = sgn (c - r u), integrating to sgn g/(V r) (ln cos(c - r u) - ln cos c).
double RollHeadingChange(const TankerSegment& s, double airspeed, bool roll_in, double u) {
  const double sgn = s.bank_rad > 0.0 ? 1.0 : -1.0;
  const double r = s.roll_rate_radps;
  const double k = sgn * kStandardGravity / (airspeed * r);
  if (roll_in) return -k * std::log(std::cos(r * u));
  const double c = std::abs(s.bank_rad);
  return k * (std::log(std::cos(c - r * u)) - std::log(std::cos(c)));
}

/// Bank and its rate u [s] into a roll phase.
BankHistory RollBank(const TankerSegment& s, bool roll_in, double u) {
  const double sgn = s.bank_rad > 0.0 ? 1.0 : -1.0;
  if (Ramped(s)) {
    const RollProfile p = Profile(s);
    const BankHistory f = ProfileAt(p, u);
    BankHistory b;
    b.bank_rad = roll_in ? sgn * f.bank_rad : sgn * (p.bank - f.bank_rad);
    b.bank_rate_radps = roll_in ? sgn * f.bank_rate_radps : -sgn * f.bank_rate_radps;
    b.bank_accel_radps2 = roll_in ? sgn * f.bank_accel_radps2 : -sgn * f.bank_accel_radps2;
    return b;
  }
  const double r = s.roll_rate_radps;
  BankHistory b;
  b.bank_rad = roll_in ? sgn * r * u : sgn * (std::abs(s.bank_rad) - r * u);
  b.bank_rate_radps = roll_in ? sgn * r : -sgn * r;
  return b;
}

/// Heading change g/V int_a^b tan(phi(u)) du of a ramped roll phase [rad]: five-point
/// Gauss-Legendre on each piece of [a, b] between the profile's breakpoints, where phi is a
/// polynomial of degree <= 2 and tan(phi) smooth.
double RampHeadingChange(const TankerSegment& s, double airspeed, bool roll_in, double a,
                         double b) {
  const RollProfile p = Profile(s);
  const std::array<double, 4> cuts = {a, std::clamp(p.t_ramp, a, b),
                                      std::clamp(p.t_ramp + p.t_hold, a, b), b};
  double sum = 0.0;
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const double h = cuts[c + 1] - cuts[c];
    if (!(h > 0.0)) continue;
    double piece = 0.0;
    for (std::size_t j = 0; j < kGaussNodes.size(); ++j) {
      piece +=
          kGaussWeights[j] * std::tan(RollBank(s, roll_in, cuts[c] + kGaussNodes[j] * h).bank_rad);
    }
    sum += h * piece;
  }
  return kStandardGravity / airspeed * sum;
}

/// Cubic Hermite interpolation at u [s] of values `y` with rates `dy` on the uniform nodes of
/// step `h` [s] (clamped to the table).
template <class T>
T Hermite(const std::vector<T>& y, const std::vector<T>& dy, double h, double u) {
  const auto intervals = static_cast<long>(y.size()) - 1;
  const long k = std::clamp(static_cast<long>(std::floor(u / h)), 0L, intervals - 1);
  const double x = u / h - static_cast<double>(k);
  const double x2 = x * x;
  const double x3 = x2 * x;
  const auto i = static_cast<std::size_t>(k);
  return (2.0 * x3 - 3.0 * x2 + 1.0) * y[i] + (x3 - 2.0 * x2 + x) * h * dy[i] +
         (-2.0 * x3 + 3.0 * x2) * y[i + 1] + (x3 - x2) * h * dy[i + 1];
}

/// A ramped roll table's heading change at u [s] into the phase.
double RollTableHeading(const TankerPlan::RollTable& table, double u) {
  return Hermite(table.psi, table.psi_rate, table.step_s, u);
}

/// Position (and, for a ramped turn, heading) table of a roll phase starting at heading
/// `heading0`, over its first `cover_s` [s] (the part inside the run; at least
/// kMinRollIntervals steps or the whole phase, at most the whole phase).
TankerPlan::RollTable MakeRollTable(const TankerSegment& s, double airspeed, double heading0,
                                    bool roll_in, double cover_s) {
  const double t_roll = RollTime(s);
  const double t_cover =
      std::clamp(cover_s, std::min(t_roll, kMinRollIntervals * kRollTableStep), t_roll);
  const int n = std::max(kMinRollIntervals, static_cast<int>(std::ceil(t_cover / kRollTableStep)));
  const bool ramped = Ramped(s);
  TankerPlan::RollTable table;
  table.step_s = t_cover / n;
  table.p_NE.resize(static_cast<std::size_t>(n) + 1);
  table.v_NE.resize(static_cast<std::size_t>(n) + 1);
  if (ramped) {
    table.psi.assign(static_cast<std::size_t>(n) + 1, 0.0);
    table.psi_rate.assign(static_cast<std::size_t>(n) + 1, 0.0);
  }
  // heading change at u inside interval k (starting at node k)
  auto heading_change = [&](int k, double u) -> double {
    if (!ramped) return RollHeadingChange(s, airspeed, roll_in, u);
    const double u_k = k * table.step_s;
    return table.psi[static_cast<std::size_t>(k)] +
           RampHeadingChange(s, airspeed, roll_in, u_k, std::max(u, u_k));
  };
  auto velocity = [&](int k, double u) -> Eigen::Vector2d {
    const double psi = heading0 + heading_change(k, u);
    return Eigen::Vector2d(airspeed * std::cos(psi), airspeed * std::sin(psi));
  };
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k <= n; ++k) {
    const double u0 = k * table.step_s;
    const auto i = static_cast<std::size_t>(k);
    if (ramped) {
      if (k > 0) table.psi[i] = heading_change(k - 1, u0);
      table.psi_rate[i] = kStandardGravity * std::tan(RollBank(s, roll_in, u0).bank_rad) / airspeed;
    }
    table.p_NE[i] = p;
    table.v_NE[i] = velocity(k, u0);
    if (k == n) break;
    // the exact velocity integrated over the interval (Gauss-Legendre, degree 9)
    Eigen::Vector2d dp = Eigen::Vector2d::Zero();
    for (std::size_t j = 0; j < kGaussNodes.size(); ++j) {
      dp += kGaussWeights[j] * velocity(k, u0 + kGaussNodes[j] * table.step_s);
    }
    p += table.step_s * dp;
  }
  return table;
}

/// Heading change over a whole roll-in (or roll-out) [rad].
double RollPhaseHeadingChange(const TankerSegment& s, double airspeed, bool roll_in,
                              const TankerPlan::RollTable& table) {
  if (Ramped(s)) return table.psi.back();
  return RollHeadingChange(s, airspeed, roll_in, RollTime(s));
}

/// A roll table's horizontal position at u [s] into the phase.
Eigen::Vector2d RollTablePosition(const TankerPlan::RollTable& table, double u) {
  return Hermite(table.p_NE, table.v_NE, table.step_s, u);
}

/// Flight straight and level at constant speed, tau [s] after `start`.
TankerMotion Straight(const TankerPlan::Start& start, double tau) {
  TankerMotion m;
  m.heading_rad = start.heading_rad;
  m.airspeed_mps = start.airspeed_mps;
  const Vec3 d = Horizontal(start.heading_rad);
  m.p_W = start.p_W + start.airspeed_mps * tau * d;
  m.v_W = start.airspeed_mps * d;
  return m;
}

/// A coordinated level turn tau [s] into the segment.
TankerMotion Turn(const TankerSegment& s, const TankerPlan::Start& start,
                  const TankerPlan::RollTable& in, const TankerPlan::RollTable& out, double tau) {
  const double v = start.airspeed_mps;
  const double t_roll = RollTime(s);
  const double t_hold = std::max(0.0, s.duration_s - 2.0 * t_roll);
  const double hold_rate = kStandardGravity * std::tan(s.bank_rad) / v;
  // the state at the start of the hold and of the roll-out
  const double psi1 = start.heading_rad + RollPhaseHeadingChange(s, v, true, in);
  const Eigen::Vector2d p1 = start.p_W.head<2>() + in.p_NE.back();
  auto chord = [&](double u) -> Eigen::Vector2d {
    const double delta = hold_rate * u;
    const double psi_mid = psi1 + 0.5 * delta;
    return Eigen::Vector2d(std::cos(psi_mid), std::sin(psi_mid)) *
           (2.0 * v / hold_rate * std::sin(0.5 * delta));
  };
  TankerMotion m;
  m.airspeed_mps = v;
  Eigen::Vector2d p_NE = Eigen::Vector2d::Zero();
  if (tau < t_roll) {
    const BankHistory b = RollBank(s, true, tau);
    m.bank_rad = b.bank_rad;
    m.bank_rate = b.bank_rate_radps;
    m.bank_accel = b.bank_accel_radps2;
    m.heading_rad = start.heading_rad +
                    (Ramped(s) ? RollTableHeading(in, tau) : RollHeadingChange(s, v, true, tau));
    p_NE = start.p_W.head<2>() + RollTablePosition(in, tau);
  } else if (tau < t_roll + t_hold) {
    const double u = tau - t_roll;
    m.bank_rad = s.bank_rad;
    m.heading_rad = psi1 + hold_rate * u;
    p_NE = p1 + chord(u);
  } else {
    const double u = std::min(tau - t_roll - t_hold, t_roll);
    const BankHistory b = RollBank(s, false, u);
    m.bank_rad = b.bank_rad;
    m.bank_rate = b.bank_rate_radps;
    m.bank_accel = b.bank_accel_radps2;
    const double psi2 = psi1 + hold_rate * t_hold;
    m.heading_rad =
        psi2 + (Ramped(s) ? RollTableHeading(out, u) : RollHeadingChange(s, v, false, u));
    p_NE = p1 + chord(t_hold) + RollTablePosition(out, u);
  }
  const double cos_bank = std::cos(m.bank_rad);
  m.heading_rate = kStandardGravity * std::tan(m.bank_rad) / v;
  m.heading_accel = kStandardGravity * m.bank_rate / (v * cos_bank * cos_bank);
  m.p_W = Vec3(p_NE.x(), p_NE.y(), start.p_W.z());
  m.v_W = v * Horizontal(m.heading_rad);
  m.a_W = v * m.heading_rate * Vec3(-std::sin(m.heading_rad), std::cos(m.heading_rad), 0.0);
  return m;
}

/// Level flight at constant acceleration tau [s] into the segment.
TankerMotion SpeedChange(const TankerSegment& s, const TankerPlan::Start& start, double tau) {
  const double accel = (s.target_airspeed_mps - start.airspeed_mps) / s.duration_s;
  const Vec3 d = Horizontal(start.heading_rad);
  TankerMotion m;
  m.heading_rad = start.heading_rad;
  m.airspeed_mps = start.airspeed_mps + accel * tau;
  m.p_W = start.p_W + (start.airspeed_mps * tau + 0.5 * accel * tau * tau) * d;
  m.v_W = m.airspeed_mps * d;
  m.a_W = accel * d;
  return m;
}

/// Straight and level with a (1 - cos) heave pulse tau [s] into the segment:
/// z = A/2 (1 - cos(2 pi tau / T)) for tau < T, then 0.
TankerMotion VerticalGust(const TankerSegment& s, const TankerPlan::Start& start, double tau) {
  TankerMotion m = Straight(start, tau);
  if (tau < s.gust_period_s) {
    const double w = 2.0 * std::numbers::pi / s.gust_period_s;
    const double half = 0.5 * s.gust_amplitude_m;
    m.p_W.z() += half * (1.0 - std::cos(w * tau));
    m.v_W.z() = half * w * std::sin(w * tau);
    m.a_W.z() = half * w * w * std::cos(w * tau);
  }
  return m;
}

/// Straight and level tau [s] into the segment, the reference point moved by h [m] along the
/// unit vector `direction` at the rate h_dot [m/s] and acceleration h_ddot [m/s^2].
TankerMotion Displaced(const TankerPlan::Start& start, double tau, const Vec3& direction, double h,
                       double h_dot, double h_ddot) {
  TankerMotion m = Straight(start, tau);
  m.p_W += h * direction;
  m.v_W += h_dot * direction;
  m.a_W = h_ddot * direction;
  m.still_air = true;
  return m;
}

/// A displacement and its first two derivatives.
struct Excursion {
  double h = 0.0;       ///< [m]
  double h_dot = 0.0;   ///< [m/s]
  double h_ddot = 0.0;  ///< [m/s^2]
};

/// The heave or sway h = A e(tau) sin(2 pi f tau) of segment `s`, tau [s] into it.
Excursion Sinusoid(const TankerSegment& s, double tau) {
  const double total = s.cycles / s.frequency_hz;
  if (!(tau >= 0.0 && tau < total)) return {};
  const double ramp = s.ramp_cycles / s.frequency_hz;
  const double k = std::numbers::pi / ramp;
  // the envelope rises over the first ramp and falls as its mirror image over the last
  double e = 1.0, de = 0.0, dde = 0.0;
  const bool rising = tau < ramp;
  if (rising || tau > total - ramp) {
    const double u = rising ? tau : total - tau;
    const double sign = rising ? 1.0 : -1.0;
    e = 0.5 * (1.0 - std::cos(k * u));
    de = sign * 0.5 * k * std::sin(k * u);
    dde = 0.5 * k * k * std::cos(k * u);
  }
  const double w = 2.0 * std::numbers::pi * s.frequency_hz;
  const double sn = std::sin(w * tau);
  const double cs = std::cos(w * tau);
  const double a = s.amplitude_m;
  return {a * e * sn, a * (de * sn + e * w * cs),
          a * (dde * sn + 2.0 * de * w * cs - e * w * w * sn)};
}

/// The lateral offset d S(tau / T_r) of segment `s`, S(u) = 10u^3 - 15u^4 + 6u^5.
Excursion Offset(const TankerSegment& s, double tau) {
  const double u = std::clamp(tau / s.ramp_s, 0.0, 1.0);
  const double d = s.offset_m;
  const double t = s.ramp_s;
  return {d * u * u * u * (10.0 - 15.0 * u + 6.0 * u * u),
          d * 30.0 * u * u * (1.0 - u) * (1.0 - u) / t,
          d * 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (t * t)};
}

/// Right of the track at `heading` [rad], horizontal.
Vec3 RightOf(double heading_rad) { return {-std::sin(heading_rad), std::cos(heading_rad), 0.0}; }

/// Largest |h''| of a heave or sway [m/s^2]: A w^2 between the ramps, the rise sampled (the
/// fall is its mirror image).
double SinusoidPeakAcceleration(const TankerSegment& s) {
  const double w = 2.0 * std::numbers::pi * s.frequency_hz;
  double peak = std::abs(s.amplitude_m) * w * w;
  const double ramp = s.ramp_cycles / s.frequency_hz;
  for (int i = 0; i <= kEnvelopeSamples; ++i) {
    peak = std::max(peak, std::abs(Sinusoid(s, ramp * i / kEnvelopeSamples).h_ddot));
  }
  return peak;
}

/// The tanker at tau [s] into segment `s` that starts at `start`.
TankerMotion SegmentAt(const TankerSegment& s, const TankerPlan::Start& start,
                       const TankerPlan::RollTable& roll_in, const TankerPlan::RollTable& roll_out,
                       double tau) {
  switch (s.kind) {
    case TankerSegment::Kind::kTurn:
      return Turn(s, start, roll_in, roll_out, tau);
    case TankerSegment::Kind::kSpeedChange:
      return SpeedChange(s, start, tau);
    case TankerSegment::Kind::kVerticalGust:
      return VerticalGust(s, start, tau);
    case TankerSegment::Kind::kHeave: {
      const Excursion x = Sinusoid(s, tau);
      return Displaced(start, tau, Vec3::UnitZ(), x.h, x.h_dot, x.h_ddot);
    }
    case TankerSegment::Kind::kSway: {
      const Excursion x = Sinusoid(s, tau);
      return Displaced(start, tau, RightOf(start.heading_rad), x.h, x.h_dot, x.h_ddot);
    }
    case TankerSegment::Kind::kLateralOffset: {
      const Excursion x = Offset(s, tau);
      return Displaced(start, tau, RightOf(start.heading_rad), x.h, x.h_dot, x.h_ddot);
    }
    case TankerSegment::Kind::kStraight:
      break;
  }
  return Straight(start, tau);
}

/// The tanker at time t [s].
TankerMotion TankerAt(const Scenario& sc, double t) {
  const TankerPlan& plan = sc.plan;
  TankerPlan::Start initial;
  initial.p_W = sc.tanker_start_W;
  initial.heading_rad = sc.tanker_heading_rad;
  initial.airspeed_mps = sc.tanker_airspeed_mps;
  if (plan.starts.size() != sc.segments.size() + 1 || t < 0.0) return Straight(initial, t);
  const TankerPlan::Start& last = plan.starts.back();
  if (t >= last.t_s) return Straight(last, t - last.t_s);
  const auto it = std::upper_bound(plan.starts.begin(), plan.starts.end(), t,
                                   [](double x, const TankerPlan::Start& s) { return x < s.t_s; });
  const auto i = static_cast<std::size_t>(it - plan.starts.begin()) - 1;
  return SegmentAt(sc.segments[i], plan.starts[i], plan.roll_in[i], plan.roll_out[i],
                   t - plan.starts[i].t_s);
}

/// Position, velocity and acceleration of a point.
struct PointMotion {
  Vec3 p = Vec3::Zero();  ///< [m]
  Vec3 v = Vec3::Zero();  ///< [m/s]
  Vec3 a = Vec3::Zero();  ///< [m/s^2]
};

/// A point fixed at r_B in a body at (p, v, a) with rotation R, angular velocity w_W and angular
/// acceleration w_dot_W (both in W).
PointMotion Carried(const PointMotion& body, const Mat3& R, const Vec3& w_W, const Vec3& w_dot_W,
                    const Vec3& r_B) {
  const Vec3 r = R * r_B;
  return {body.p + r, body.v + w_W.cross(r), body.a + w_dot_W.cross(r) + w_W.cross(w_W.cross(r))};
}

/// Probe tip (trail, lateral, drop) [m] and its rate [m/s] at t [s] on the receiver path.
void ProbePathAt(const ReceiverPath& path, double t, Vec3& tld, Vec3& tld_rate) {
  tld_rate.setZero();
  const std::vector<double>& times = path.time_s;
  if (t <= times.front()) {
    tld = path.probe_tld_m.front();
    return;
  }
  if (t >= times.back()) {
    tld = path.probe_tld_m.back();
    return;
  }
  const auto i =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  const double dt = times[i + 1] - times[i];
  tld_rate = (path.probe_tld_m[i + 1] - path.probe_tld_m[i]) / dt;
  tld = path.probe_tld_m[i] + (t - times[i]) * tld_rate;
}

}  // namespace

ScenarioError::ScenarioError(std::string key, const std::string& rule)
    : InputError(rule), key_(std::move(key)) {}

namespace {

/// Throws the ScenarioError of `key` with `what`.
[[noreturn]] void Fail(const std::string& key, const std::string& what) {
  throw ScenarioError(key, what);
}

/// The rules of a turn segment `name`.
void CheckTurn(const TankerSegment& s, const std::string& name) {
  const double bank_deg = s.bank_rad / kDegToRad;
  if (!(std::abs(bank_deg) > 0.0 && std::abs(bank_deg) <= 60.0)) {
    Fail(name + ".bank_deg", name + ".bank_deg = " + FormatNumber(bank_deg) +
                                 " deg: must be non-zero and within [-60, 60] deg");
  }
  const double rate_deg = s.roll_rate_radps / kDegToRad;
  if (!(rate_deg > 0.0 && rate_deg <= 90.0)) {
    Fail(name + ".roll_rate_deg_per_s", name + ".roll_rate_deg_per_s = " + FormatNumber(rate_deg) +
                                            " deg/s: must be in (0, 90] deg/s");
  }
  const double accel_deg = s.roll_accel_radps2 / kDegToRad;
  if (!(std::isfinite(accel_deg) && accel_deg >= 0.0)) {
    Fail(name + ".roll_acceleration_deg_per_s2",
         name + ".roll_acceleration_deg_per_s2 = " + FormatNumber(accel_deg) +
             " deg/s^2: must be finite and > 0 deg/s^2");
  }
  // the slack forgives the rounding of deg -> rad in a turn that only rolls in and out
  const double rolling = 2.0 * RollTime(s);
  if (!(rolling <= s.duration_s * (1.0 + 8.0 * std::numeric_limits<double>::epsilon()))) {
    std::string rule = "2 |bank_deg| / roll_rate_deg_per_s";
    if (Ramped(s)) {
      rule = Profile(s).t_hold > 0.0
                 ? "2 (|bank_deg| / roll_rate_deg_per_s + roll_rate_deg_per_s / "
                   "roll_acceleration_deg_per_s2)"
                 : "4 sqrt(|bank_deg| / roll_acceleration_deg_per_s2)";
    }
    Fail(name + ".duration_s", name + ".duration_s = " + FormatNumber(s.duration_s) +
                                   " s: must be >= the roll-in and roll-out time " + rule + " = " +
                                   FormatNumber(rolling) + " s");
  }
}

/// The rules of a speed change `name` from `airspeed` [m/s].
void CheckSpeedChange(const TankerSegment& s, const std::string& name, double airspeed) {
  const double target = s.target_airspeed_mps;
  if (!(target >= kMinAirspeed_mps && target <= kMaxAirspeed_mps)) {
    Fail(name + ".target_airspeed_mps", name + ".target_airspeed_mps = " + FormatNumber(target) +
                                            " m/s: must be in [" + FormatNumber(kMinAirspeed_mps) +
                                            ", " + FormatNumber(kMaxAirspeed_mps) + "] m/s");
  }
  const double accel = std::abs(target - airspeed) / s.duration_s;
  if (!(accel <= kMaxSpeedChangeAcceleration)) {
    Fail(name + ".duration_s",
         name + ".duration_s = " + FormatNumber(s.duration_s) + " s: the change from " +
             FormatNumber(airspeed) + " to " + FormatNumber(target) + " m/s takes " +
             FormatNumber(accel) +
             " m/s^2: must be <= " + FormatNumber(kMaxSpeedChangeAcceleration) + " m/s^2");
  }
}

/// The rules of a 1-cos vertical gust `name`.
void CheckVerticalGust(const TankerSegment& s, const std::string& name) {
  if (!std::isfinite(s.gust_amplitude_m) || std::abs(s.gust_amplitude_m) > 50.0) {
    Fail(name + ".gust_amplitude_m", name +
                                         ".gust_amplitude_m = " + FormatNumber(s.gust_amplitude_m) +
                                         " m: must be in [-50, 50] m");
  }
  if (!(s.gust_period_s > 0.0 && s.gust_period_s <= s.duration_s)) {
    Fail(name + ".gust_period_s",
         name + ".gust_period_s = " + FormatNumber(s.gust_period_s) +
             " s: must be > 0 s and <= duration_s = " + FormatNumber(s.duration_s) + " s");
  }
  const double w = 2.0 * std::numbers::pi / s.gust_period_s;
  const double peak_accel = 0.5 * std::abs(s.gust_amplitude_m) * w * w;
  if (!(peak_accel <= kMaxHeaveAcceleration)) {
    Fail(name + ".gust_period_s", name + ".gust_period_s = " + FormatNumber(s.gust_period_s) +
                                      " s: the pulse of " + FormatNumber(s.gust_amplitude_m) +
                                      " m peaks at 2 pi^2 |A| / T^2 = " + FormatNumber(peak_accel) +
                                      " m/s^2: must be <= " + FormatNumber(kMaxHeaveAcceleration) +
                                      " m/s^2 (1 g)");
  }
}

/// The rules of a heave or sway sinusoid `name`.
void CheckSinusoid(const TankerSegment& s, const std::string& name) {
  if (!(std::isfinite(s.amplitude_m) && std::abs(s.amplitude_m) <= kMaxExcursion)) {
    Fail(name + ".amplitude_m", name + ".amplitude_m = " + FormatNumber(s.amplitude_m) +
                                    " m: must be in [-" + FormatNumber(kMaxExcursion) + ", " +
                                    FormatNumber(kMaxExcursion) + "] m");
  }
  if (!(s.frequency_hz > 0.0 && s.frequency_hz <= kMaxExcursionFrequency)) {
    Fail(name + ".frequency_hz", name + ".frequency_hz = " + FormatNumber(s.frequency_hz) +
                                     " Hz: must be in (0, " + FormatNumber(kMaxExcursionFrequency) +
                                     "] Hz");
  }
  if (!(s.cycles >= 1)) {
    Fail(name + ".cycles", name + ".cycles = " + std::to_string(s.cycles) + ": must be >= 1");
  }
  if (!(s.ramp_cycles > 0.0 && s.ramp_cycles <= 0.5 * s.cycles)) {
    Fail(name + ".ramp_cycles",
         name + ".ramp_cycles = " + FormatNumber(s.ramp_cycles) +
             ": must be > 0 and <= cycles / 2 = " + FormatNumber(0.5 * s.cycles) +
             " (the rise and the fall may not overlap)");
  }
  const double length = s.cycles / s.frequency_hz;
  if (!(length <= s.duration_s * (1.0 + 8.0 * std::numeric_limits<double>::epsilon()))) {
    Fail(name + ".duration_s",
         name + ".duration_s = " + FormatNumber(s.duration_s) +
             " s: must be >= cycles / frequency_hz = " + FormatNumber(length) + " s");
  }
  const double peak = SinusoidPeakAcceleration(s);
  if (!(peak <= kMaxExcursionAcceleration)) {
    Fail(name + ".amplitude_m",
         name + ".amplitude_m = " + FormatNumber(s.amplitude_m) + " m at " +
             FormatNumber(s.frequency_hz) + " Hz (ramp_cycles " + FormatNumber(s.ramp_cycles) +
             ") accelerates the tanker by " + FormatNumber(peak) +
             " m/s^2: must be <= " + FormatNumber(kMaxExcursionAcceleration) + " m/s^2 (1.5 g)");
  }
}

/// The rules of a lateral offset `name`.
void CheckLateralOffset(const TankerSegment& s, const std::string& name) {
  if (!(std::isfinite(s.offset_m) && std::abs(s.offset_m) <= kMaxExcursion)) {
    Fail(name + ".offset_m", name + ".offset_m = " + FormatNumber(s.offset_m) +
                                 " m: must be in [-" + FormatNumber(kMaxExcursion) + ", " +
                                 FormatNumber(kMaxExcursion) + "] m");
  }
  if (!(s.ramp_s > 0.0 && s.ramp_s <= s.duration_s)) {
    Fail(name + ".ramp_s",
         name + ".ramp_s = " + FormatNumber(s.ramp_s) +
             " s: must be > 0 s and <= duration_s = " + FormatNumber(s.duration_s) + " s");
  }
  // S'' peaks at 10 / sqrt(3) where u = (3 - sqrt 3) / 6
  const double peak = std::abs(s.offset_m) * 10.0 / std::sqrt(3.0) / (s.ramp_s * s.ramp_s);
  if (!(peak <= kMaxExcursionAcceleration)) {
    Fail(name + ".ramp_s",
         name + ".ramp_s = " + FormatNumber(s.ramp_s) + " s: the offset of " +
             FormatNumber(s.offset_m) +
             " m accelerates the tanker by 10 |d| / (sqrt(3) T^2) = " + FormatNumber(peak) +
             " m/s^2: must be <= " + FormatNumber(kMaxExcursionAcceleration) + " m/s^2 (1.5 g)");
  }
}

/// The rules of the receiver's path.
void CheckReceiver(const Scenario& sc) {
  const ReceiverPath& r = sc.receiver;
  if (r.present) {
    if (r.time_s.empty() || r.time_s.size() != r.probe_tld_m.size()) {
      Fail("receiver.waypoints", "receiver.waypoints: must have at least one waypoint");
    }
    if (r.time_s.size() > kMaxScenarioWaypoints) {
      Fail("receiver.waypoints", "receiver.waypoints has " + std::to_string(r.time_s.size()) +
                                     " entries: at most " + std::to_string(kMaxScenarioWaypoints));
    }
    for (std::size_t i = 0; i < r.time_s.size(); ++i) {
      const std::string name = "receiver.waypoints[" + std::to_string(i) + "]";
      if (!(std::isfinite(r.time_s[i]) && r.time_s[i] >= 0.0)) {
        Fail(name + ".time_s",
             name + ".time_s = " + FormatNumber(r.time_s[i]) + " s: must be finite and >= 0 s");
      }
      if (i > 0 && !(r.time_s[i] > r.time_s[i - 1])) {
        Fail(name + ".time_s", name + ".time_s = " + FormatNumber(r.time_s[i]) +
                                   " s: must be > the previous waypoint's time " +
                                   FormatNumber(r.time_s[i - 1]) + " s");
      }
      const Vec3& tld = r.probe_tld_m[i];
      if (!tld.allFinite() || !(tld.x() > 0.0)) {
        Fail(name + ".probe_tld_m", name + ".probe_tld_m[0] = " + FormatNumber(tld.x()) +
                                        " m: the trail must be > 0 m (behind the hose exit)");
      }
    }
    if (r.id == sc.tanker_id) {
      Fail("receiver.id", "receiver.id = " + std::to_string(r.id) +
                              ": must differ from tanker.id = " + std::to_string(sc.tanker_id));
    }
  }
}

/// The rules of a trajectory table: it replaces the segments, and the run stays inside it.
void CheckTrajectory(const Scenario& sc) {
  const TankerTrajectory& tr = sc.trajectory;
  if (tr.empty()) return;
  if (tr.second.size() != tr.time_s.size()) {
    Fail("tanker.trajectory_file",
         "tanker.trajectory_file '" + tr.source + "': the table is not fitted (at least " +
             std::to_string(kMinTrajectoryRows) + " rows, times strictly increasing)");
  }
  if (!sc.segments.empty()) {
    Fail("tanker.segments",
         "tanker.segments: a scenario with tanker.trajectory_file has no segments");
  }
  if (!(sc.duration_s <= tr.span_s() * (1.0 + 8.0 * std::numeric_limits<double>::epsilon()))) {
    Fail("duration_s", "duration_s = " + FormatNumber(sc.duration_s) +
                           " s: must be <= the trajectory's span " + FormatNumber(tr.span_s()) +
                           " s (" + tr.source + ", first row to last)");
  }
}

/// The rules of the configuration overrides a scenario carries.
void CheckOverrides(const Scenario& sc) {
  for (std::size_t i = 0; i < sc.config_overrides.size(); ++i) {
    const std::string& o = sc.config_overrides[i];
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      Fail("config_overrides",
           "config_overrides[" + std::to_string(i) + "] = '" + o + "': expected dotted.key=value");
    }
    // a scenario file travels between people: it may change the physics, never the node's own
    // settings (its domain, QoS file, real-time priority, ids)
    if (o.compare(0, 5, "node.") == 0 || o.compare(0, 5, "node=") == 0) {
      Fail("config_overrides", "config_overrides[" + std::to_string(i) + "] = '" + o +
                                   "': a scenario may not set node.* (the node's own settings)");
    }
  }
}

}  // namespace

void CheckScenario(const Scenario& sc) {
  if (!(sc.duration_s > 0.0 && sc.duration_s <= kMaxScenarioDuration_s)) {
    Fail("duration_s", "duration_s = " + FormatNumber(sc.duration_s) + " s: must be in (0, " +
                           FormatNumber(kMaxScenarioDuration_s) + "] s");
  }
  if (!sc.tanker_start_W.allFinite() || !std::isfinite(sc.tanker_heading_rad) ||
      !std::isfinite(sc.tanker_alpha_rad)) {
    Fail("tanker", "tanker start state: must be finite");
  }
  if (!(sc.tanker_start_W.z() >= -kMaxAltitude_m && sc.tanker_start_W.z() <= -kMinAltitude_m)) {
    Fail("tanker.start_position_m",
         "tanker.start_position_m[2] = " + FormatNumber(sc.tanker_start_W.z()) +
             " m: must be in [" + FormatNumber(-kMaxAltitude_m) + ", " +
             FormatNumber(-kMinAltitude_m) + "] m (down; altitude " + FormatNumber(kMinAltitude_m) +
             " to " + FormatNumber(kMaxAltitude_m) + " m)");
  }
  if (!(sc.tanker_airspeed_mps >= kMinAirspeed_mps && sc.tanker_airspeed_mps <= kMaxAirspeed_mps)) {
    Fail("tanker.true_airspeed_mps",
         "tanker.true_airspeed_mps = " + FormatNumber(sc.tanker_airspeed_mps) +
             " m/s: must be in [" + FormatNumber(kMinAirspeed_mps) + ", " +
             FormatNumber(kMaxAirspeed_mps) + "] m/s");
  }
  if (sc.segments.size() > kMaxScenarioSegments) {
    Fail("tanker.segments", "tanker.segments has " + std::to_string(sc.segments.size()) +
                                " entries: at most " + std::to_string(kMaxScenarioSegments));
  }
  double airspeed = sc.tanker_airspeed_mps;
  for (std::size_t i = 0; i < sc.segments.size(); ++i) {
    const TankerSegment& s = sc.segments[i];
    const std::string name = "tanker.segments[" + std::to_string(i) + "]";
    if (!(s.duration_s > 0.0 && s.duration_s <= kMaxScenarioDuration_s)) {
      Fail(name + ".duration_s", name + ".duration_s = " + FormatNumber(s.duration_s) +
                                     " s: must be in (0, " + FormatNumber(kMaxScenarioDuration_s) +
                                     "] s");
    }
    switch (s.kind) {
      case TankerSegment::Kind::kTurn:
        CheckTurn(s, name);
        break;
      case TankerSegment::Kind::kSpeedChange:
        CheckSpeedChange(s, name, airspeed);
        airspeed = s.target_airspeed_mps;
        break;
      case TankerSegment::Kind::kVerticalGust:
        CheckVerticalGust(s, name);
        break;
      case TankerSegment::Kind::kHeave:
      case TankerSegment::Kind::kSway:
        CheckSinusoid(s, name);
        break;
      case TankerSegment::Kind::kLateralOffset:
        CheckLateralOffset(s, name);
        break;
      case TankerSegment::Kind::kStraight:
        break;
    }
  }
  CheckTrajectory(sc);
  CheckReceiver(sc);
  CheckOverrides(sc);
}

namespace {

/// The segment-start states and roll tables, up to the end of the run (duration_s): a segment
/// that starts after it is not flown (zero length), one that spans it ends there, so the tables
/// cost the run's length whatever the segments' own durations.
TankerPlan MakePlan(const Scenario& sc) {
  TankerPlan plan;
  TankerPlan::Start start;
  start.p_W = sc.tanker_start_W;
  start.heading_rad = sc.tanker_heading_rad;
  start.airspeed_mps = sc.tanker_airspeed_mps;
  plan.starts.push_back(start);
  plan.roll_in.resize(sc.segments.size());
  plan.roll_out.resize(sc.segments.size());
  for (std::size_t i = 0; i < sc.segments.size(); ++i) {
    const TankerSegment& s = sc.segments[i];
    const double left = sc.duration_s - start.t_s;  // run time left at the segment's start
    if (!(left > 0.0)) {
      plan.starts.push_back(start);
      continue;
    }
    if (s.kind == TankerSegment::Kind::kTurn) {
      const double v = start.airspeed_mps;
      const double t_roll = RollTime(s);
      const double t_hold = std::max(0.0, s.duration_s - 2.0 * t_roll);
      plan.roll_in[i] = MakeRollTable(s, v, start.heading_rad, true, left);
      const double psi2 = start.heading_rad + RollPhaseHeadingChange(s, v, true, plan.roll_in[i]) +
                          kStandardGravity * std::tan(s.bank_rad) / v * t_hold;
      plan.roll_out[i] = MakeRollTable(s, v, psi2, false, left - t_roll - t_hold);
    }
    // the segment's own formulas at its last instant (inside the run) start the next one
    const double flown = std::min(s.duration_s, left);
    const TankerMotion end = SegmentAt(s, start, plan.roll_in[i], plan.roll_out[i], flown);
    start.t_s += flown;
    start.p_W = end.p_W;
    start.heading_rad = end.heading_rad;
    start.airspeed_mps = end.airspeed_mps;
    plan.starts.push_back(start);
  }
  return plan;
}

}  // namespace

void PrepareScenario(Scenario& scenario) {
  try {
    CheckScenario(scenario);
  } catch (const ScenarioError& e) {
    throw ScenarioError(
        e.key(), (scenario.source.empty() ? "<scenario>" : scenario.source) + ": " + e.what());
  }
  scenario.plan = MakePlan(scenario);
}

namespace {

/// The tanker's motion, its frames T and A, and its air data at one time.
struct TankerFrames {
  PointMotion point;             ///< reference point [m, m/s, m/s^2]
  Quat q_WT = Quat::Identity();  ///< attitude [-]
  Vec3 w_WT = Vec3::Zero();      ///< angular velocity of T, in W [rad/s]
  Vec3 w_dot_WT = Vec3::Zero();  ///< angular acceleration of T, in W [rad/s^2]
  double heading_A = 0.0;        ///< heading of frame A [rad]
  Vec3 w_WA = Vec3::Zero();      ///< angular velocity of A, in W [rad/s]
  Vec3 w_dot_WA = Vec3::Zero();  ///< angular acceleration of A, in W [rad/s^2]
  double airspeed_mps = 0.0;     ///< true airspeed [m/s]
  double alpha_rad = 0.0;        ///< angle of attack [rad]
  double beta_rad = 0.0;         ///< sideslip [rad]
};

/// Air data of the velocity `v_W` through still air for attitude `R_WT`: TAS, alpha, beta.
void StillAirData(const Mat3& R_WT, const Vec3& v_W, TankerFrames& f) {
  const Vec3 v_T = R_WT.transpose() * v_W;
  f.airspeed_mps = v_T.norm();
  f.alpha_rad = std::atan2(v_T.z(), v_T.x());
  f.beta_rad = std::asin(v_T.y() / f.airspeed_mps);
}

/// The tanker of the scenario's analytic segments at t [s].
TankerFrames SegmentFrames(const Scenario& scenario, double t) {
  const TankerMotion m = TankerAt(scenario, t);
  const double alpha = scenario.tanker_alpha_rad;
  TankerFrames f;
  // attitude: wind axes (heading, then bank about the horizontal velocity), then alpha
  f.q_WT =
      Quat(Eigen::AngleAxisd(m.heading_rad, Vec3::UnitZ()) *
           Eigen::AngleAxisd(m.bank_rad, Vec3::UnitX()) * Eigen::AngleAxisd(alpha, Vec3::UnitY()));
  const Vec3 x_heading = Horizontal(m.heading_rad);
  const Vec3 y_heading(-std::sin(m.heading_rad), std::cos(m.heading_rad), 0.0);
  f.w_WT = m.heading_rate * Vec3::UnitZ() + m.bank_rate * x_heading;
  f.w_dot_WT = m.heading_accel * Vec3::UnitZ() + m.bank_rate * m.heading_rate * y_heading;
  if (m.bank_accel != 0.0) f.w_dot_WT += m.bank_accel * x_heading;
  f.point = {m.p_W, m.v_W, m.a_W};
  f.airspeed_mps = m.airspeed_mps;
  f.alpha_rad = alpha;
  // the air data of the velocity through still air, the attitude unchanged
  if (m.still_air) StillAirData(f.q_WT.toRotationMatrix(), m.v_W, f);

  // frame A: heading of the body x axis' horizontal projection, psi + atan(tan(alpha) sin(phi))
  const double k = std::tan(alpha);
  const double s_phi = std::sin(m.bank_rad);
  const double c_phi = std::cos(m.bank_rad);
  const double den = 1.0 + k * k * s_phi * s_phi;
  const double offset = std::atan(k * s_phi);
  const double d_offset = k * c_phi / den;
  const double dd_offset =
      -k * s_phi * (1.0 + k * k * s_phi * s_phi + 2.0 * k * k * c_phi * c_phi) / (den * den);
  f.heading_A = m.heading_rad + offset;
  f.w_WA = (m.heading_rate + d_offset * m.bank_rate) * Vec3::UnitZ();
  f.w_dot_WA = (m.heading_accel + dd_offset * m.bank_rate * m.bank_rate) * Vec3::UnitZ();
  if (m.bank_accel != 0.0) f.w_dot_WA += d_offset * m.bank_accel * Vec3::UnitZ();
  return f;
}

/// The tanker of the scenario's trajectory table at t [s]: its spline pose, frame A from the
/// horizontal projection b_h of the body x axis b (heading atan2(b_y, b_x), rates from
/// b_dot = w x b and b_ddot = w_dot x b + w x (w x b)), air data of the velocity in still air.
TankerFrames TrajectoryFrames(const TankerTrajectory& trajectory, double t) {
  const TrajectoryPose pose = TrajectoryPoseAt(trajectory, t);
  TankerFrames f;
  f.point = {pose.p_W, pose.v_W, pose.a_W};
  f.q_WT = pose.q_WT;
  f.w_WT = pose.w_W;
  f.w_dot_WT = pose.w_dot_W;
  const Mat3 R_WT = pose.q_WT.toRotationMatrix();
  StillAirData(R_WT, pose.v_W, f);
  const Vec3 b = R_WT.col(0);
  const Vec3 b_dot = pose.w_W.cross(b);
  const Vec3 b_ddot = pose.w_dot_W.cross(b) + pose.w_W.cross(b_dot);
  const double rho2 = b.x() * b.x() + b.y() * b.y();  // > 0: |pitch| <= 60 deg
  const double rate = (b.x() * b_dot.y() - b.y() * b_dot.x()) / rho2;
  const double accel = (b.x() * b_ddot.y() - b.y() * b_ddot.x()) / rho2 -
                       2.0 * rate * (b.x() * b_dot.x() + b.y() * b_dot.y()) / rho2;
  f.heading_A = std::atan2(b.y(), b.x());
  f.w_WA = rate * Vec3::UnitZ();
  f.w_dot_WA = accel * Vec3::UnitZ();
  return f;
}

}  // namespace

SimInputs ScenarioInputsAt(const Scenario& scenario, const ScenarioGeometry& geometry,
                           double t_s) noexcept {
  const double t = std::isfinite(t_s) ? t_s : 0.0;
  const bool table = !scenario.trajectory.empty() &&
                     scenario.trajectory.second.size() == scenario.trajectory.time_s.size();
  const TankerFrames f =
      table ? TrajectoryFrames(scenario.trajectory, t) : SegmentFrames(scenario, t);
  const Mat3 R_WT = f.q_WT.toRotationMatrix();
  const Vec3& w_WT = f.w_WT;
  const Vec3& w_dot_WT = f.w_dot_WT;

  SimInputs in;
  AircraftKinematics& tk = in.tanker;
  tk.p_WB = f.point.p;
  tk.v_WB = f.point.v;
  tk.a_WB = f.point.a;
  tk.q_WB = f.q_WT;
  tk.w_WB_B = R_WT.transpose() * w_WT;
  tk.true_airspeed_mps = f.airspeed_mps;
  tk.alpha_rad = f.alpha_rad;
  tk.beta_rad = f.beta_rad;
  tk.pressure_altitude_m = -f.point.p.z();

  const ReceiverPath& path = scenario.receiver;
  if (!path.present || path.time_s.empty() || path.time_s.size() != path.probe_tld_m.size()) {
    return in;
  }
  const Vec3& w_WA = f.w_WA;
  const Vec3& w_dot_WA = f.w_dot_WA;
  const Mat3 R_WA = Eigen::AngleAxisd(f.heading_A, Vec3::UnitZ()).toRotationMatrix();

  const PointMotion exit = Carried(f.point, R_WT, w_WT, w_dot_WT, geometry.exit_T);

  Vec3 tld;
  Vec3 tld_rate;
  ProbePathAt(path, t, tld, tld_rate);
  PointMotion probe = Carried(exit, R_WA, w_WA, w_dot_WA, FromTrailLateralDrop(tld));
  const Vec3 v_rel_W = R_WA * FromTrailLateralDrop(tld_rate);
  probe.v += v_rel_W;
  probe.a += 2.0 * w_WA.cross(v_rel_W);

  // the receiver flies the tanker's attitude: its reference point is behind the probe tip
  const Vec3 r = R_WT * geometry.ProbeTipOf(path.id);
  AircraftKinematics& rc = in.receiver;
  rc.p_WB = probe.p - r;
  rc.v_WB = probe.v - w_WT.cross(r);
  rc.a_WB = probe.a - w_dot_WT.cross(r) - w_WT.cross(w_WT.cross(r));
  rc.q_WB = f.q_WT;
  rc.w_WB_B = tk.w_WB_B;
  rc.true_airspeed_mps = tk.true_airspeed_mps;
  rc.alpha_rad = tk.alpha_rad;
  rc.beta_rad = tk.beta_rad;
  rc.pressure_altitude_m = -rc.p_WB.z();
  in.receiver_present = true;
  in.receiver_id = path.id;
  return in;
}

}  // namespace aar
