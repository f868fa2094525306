#include "core/sim/linearisation_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/atmosphere/isa.hpp"

namespace aar {

LinearisationPoint ConfiguredLinearisationPoint(const HoseSimParams& params) {
  const AirProperties air = Isa(params.atmosphere, params.flight.pressure_altitude_m);
  LinearisationPoint p;
  p.true_airspeed_mps = params.flight.true_airspeed_mps;
  p.pressure_altitude_m = params.flight.pressure_altitude_m;
  p.density_kg_per_m3 = air.density;
  p.viscosity_Pa_s = air.viscosity;
  p.sideslip_rad = params.flight.sideslip_rad;
  p.apparent_gravity_A = Vec3(0.0, 0.0, kStandardGravity);
  p.hose_length_m = params.modal.steady.length;
  return p;
}

AircraftKinematics LinearisationTanker(const FlightCondition& flight,
                                       const LinearisationPoint& point) noexcept {
  AircraftKinematics t;
  const double alpha = flight.angle_of_attack_rad;
  const double beta = point.sideslip_rad;
  const double v = point.true_airspeed_mps;
  const Vec3& g = point.apparent_gravity_A;
  const double roll = std::atan2(-g.y(), g.z());
  t.q_WB = QuatFromEuler(0.0, alpha, 0.0);
  // wind axes banked about the (horizontal) flight direction, then alpha, as in a scenario turn
  if (roll != 0.0) t.q_WB = Quat(Eigen::AngleAxisd(roll, Vec3::UnitX())) * t.q_WB;
  t.p_WB = Vec3(0.0, 0.0, -point.pressure_altitude_m);
  const Quat q_level = QuatFromEuler(0.0, alpha, 0.0);
  const Vec3 v_W = q_level * Vec3(v * std::cos(alpha) * std::cos(beta), v * std::sin(beta),
                                  v * std::sin(alpha) * std::cos(beta));
  t.v_WB = roll != 0.0 ? Vec3(Eigen::AngleAxisd(roll, Vec3::UnitX()) * v_W) : v_W;
  if (point.heading_rate_radps != 0.0) {
    t.w_WB_B = t.q_WB.conjugate() * Vec3(0.0, 0.0, point.heading_rate_radps);
  }
  t.true_airspeed_mps = v;
  t.alpha_rad = alpha;
  t.beta_rad = beta;
  t.pressure_altitude_m = point.pressure_altitude_m;
  return t;
}

double GravityDirectionChange(const Vec3& a, const Vec3& b) noexcept {
  const double na = a.norm();
  const double nb = b.norm();
  if (!(na > 0.0) || !(nb > 0.0)) return 0.0;
  // atan2 of |a x b| and a . b keeps the accuracy at small angles (acos does not)
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

FlightConditionFilter FilterAtRest(const FlightConditionValues& values) noexcept {
  return FlightConditionFilter{values, values};
}

double FilterTimeConstant(const RelinearisationParams& params, double lowest_mode_hz) noexcept {
  if (!(lowest_mode_hz > 0.0) || !std::isfinite(lowest_mode_hz)) return params.filter_time_s;
  return std::max(params.filter_time_s, params.filter_mode_periods / lowest_mode_hz);
}

namespace {

/// One backward-Euler step of one stage: x += gain (u - x).
void Follow(const FlightConditionValues& u, double gain, FlightConditionValues& x) noexcept {
  x.a_A += gain * (u.a_A - x.a_A);
  x.true_airspeed_mps += gain * (u.true_airspeed_mps - x.true_airspeed_mps);
  x.sideslip_rad += gain * (u.sideslip_rad - x.sideslip_rad);
  x.pressure_altitude_m += gain * (u.pressure_altitude_m - x.pressure_altitude_m);
  x.heading_rate_radps += gain * (u.heading_rate_radps - x.heading_rate_radps);
}

/// |change| / threshold, with a zero threshold counting any change as infinitely far.
double Share(double change, double threshold) noexcept {
  const double a = std::abs(change);
  if (threshold > 0.0) return a / threshold;
  return a > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

}  // namespace

void AdvanceFilter(const FlightConditionValues& input, double dt_s, double tau_s,
                   FlightConditionFilter& filter) noexcept {
  const double gain = dt_s / (0.5 * tau_s + dt_s);
  Follow(input, gain, filter.first);
  Follow(filter.first, gain, filter.mean);
}

double RelinearisationDeparture(const LinearisationPoint& model, const LinearisationPoint& measured,
                                const RelinearisationParams& params) noexcept {
  // a length counts as changed above round-off of its arithmetic
  constexpr double kLengthRelTolerance = 1e-9;
  if (!params.enabled) return 0.0;
  if (std::abs(measured.hose_length_m - model.hose_length_m) >
      kLengthRelTolerance * model.hose_length_m) {
    return std::numeric_limits<double>::infinity();
  }
  // the largest share; a NaN share (a non-finite measurement) never wins, so it cannot arm
  double d = 0.0;
  const auto take = [&d](double share) { d = share > d ? share : d; };
  take(Share(measured.true_airspeed_mps - model.true_airspeed_mps, params.airspeed_change_mps));
  take(Share(GravityDirectionChange(model.apparent_gravity_A, measured.apparent_gravity_A),
             params.gravity_direction_change_rad));
  const double g_model = model.apparent_gravity_A.norm();
  take(Share((measured.apparent_gravity_A.norm() - g_model) / g_model, params.load_factor_change));
  take(Share((measured.density_kg_per_m3 - model.density_kg_per_m3) / model.density_kg_per_m3,
             params.density_change));
  return d;
}

bool NeedsRelinearisation(const LinearisationPoint& model, const LinearisationPoint& measured,
                          const RelinearisationParams& params) noexcept {
  return RelinearisationDeparture(model, measured, params) > 1.0;
}

}  // namespace aar
