#include "core/sim/linearisation_point.hpp"

#include <algorithm>
#include <cmath>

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

bool NeedsRelinearisation(const LinearisationPoint& model, const LinearisationPoint& measured,
                          const RelinearisationParams& params) noexcept {
  // a length counts as changed above round-off of its arithmetic
  constexpr double kLengthRelTolerance = 1e-9;
  if (!params.enabled) return false;
  if (std::abs(measured.true_airspeed_mps - model.true_airspeed_mps) > params.airspeed_change_mps) {
    return true;
  }
  if (GravityDirectionChange(model.apparent_gravity_A, measured.apparent_gravity_A) >
      params.gravity_direction_change_rad) {
    return true;
  }
  const double g_model = model.apparent_gravity_A.norm();
  if (std::abs(measured.apparent_gravity_A.norm() - g_model) >
      params.load_factor_change * g_model) {
    return true;
  }
  if (std::abs(measured.density_kg_per_m3 - model.density_kg_per_m3) >
      params.density_change * model.density_kg_per_m3) {
    return true;
  }
  return std::abs(measured.hose_length_m - model.hose_length_m) >
         kLengthRelTolerance * model.hose_length_m;
}

}  // namespace aar
