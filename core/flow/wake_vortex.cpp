#include "core/flow/wake_vortex.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"

namespace aar {

WakeVortexParams MakeWakeVortexParams(const WakeVortexSpec& w, double density, double airspeed) {
  if (!(density > 0.0) || !(airspeed > 0.0)) {
    throw ConfigError("tanker wake: density " + std::to_string(density) + " kg/m^3 and airspeed " +
                      std::to_string(airspeed) + " m/s must be positive");
  }
  WakeVortexParams p;
  p.core_model = w.core_model;
  p.vortex_spacing = w.spanwise_loading_factor * w.wing_span;
  p.airspeed = airspeed;
  const double lift = w.lift_coefficient > 0.0 ? 0.5 * density * airspeed * airspeed * w.wing_span *
                                                     w.mean_chord * w.lift_coefficient
                                               : w.tanker_mass * kStandardGravity;
  p.circulation = lift / (density * airspeed * p.vortex_spacing);
  p.core_radius0 = w.core_radius;
  p.eddy_viscosity = w.eddy_viscosity_ratio * p.circulation;
  p.descent_rate = w.descent == VortexDescentModel::kMutualInduction
                       ? p.circulation / (2.0 * std::numbers::pi * p.vortex_spacing)
                       : w.descent_rate;
  p.origin_x = w.origin_x;
  p.origin_z = w.origin_z;
  return p;
}

double VortexTangentialVelocity(VortexCoreModel model, double gamma, double r,
                                double r_c) noexcept {
  const double r2 = r * r;
  const double rc2 = r_c * r_c;
  if (model == VortexCoreModel::kBurnhamHallock) {
    return gamma / (2.0 * std::numbers::pi) * r / (r2 + rc2);
  }
  const double x = kLambOseenCoreConstant * r2 / rc2;
  // (1 - e^{-x}) / r, written with expm1 so that it stays accurate as r -> 0
  if (r == 0.0) return 0.0;
  return -gamma / (2.0 * std::numbers::pi * r) * std::expm1(-x);
}

double VortexCoreRadius(const WakeVortexParams& params, double age) noexcept {
  const double t = age > 0.0 ? age : 0.0;
  return std::sqrt(params.core_radius0 * params.core_radius0 +
                   4.0 * kLambOseenCoreConstant * params.eddy_viscosity * t);
}

Vec3 WakeVortexCentre(const WakeVortexParams& params, double side, double d, const Vec3& x_S_T,
                      const Vec3& z_S_T) noexcept {
  const Vec3 origin(params.origin_x, side * 0.5 * params.vortex_spacing, params.origin_z);
  if (d <= 0.0) return origin;
  return origin + d * x_S_T + params.descent_rate * (d / params.airspeed) * z_S_T;
}

Vec3 WakeVortexVelocity(const WakeVortexParams& params, const Vec3& p_T, const Vec3& x_S_T,
                        const Vec3& z_S_T) noexcept {
  Vec3 v = Vec3::Zero();
  const double half = 0.5 * params.vortex_spacing;
  for (const double side : {1.0, -1.0}) {
    const Vec3 origin(params.origin_x, side * half, params.origin_z);
    const Vec3 r0 = p_T - origin;
    const double d = r0.dot(x_S_T);
    // the line's centre at this station: drifted along gravity by w t, t = d / V (not ahead)
    const double age = d > 0.0 ? d / params.airspeed : 0.0;
    const Vec3 centre_offset = params.descent_rate * age * z_S_T;
    const Vec3 h = r0 - d * x_S_T - centre_offset;
    const double hn = h.norm();
    if (hn == 0.0) continue;  // on the axis: the induced velocity is zero by symmetry
    const double r_c = VortexCoreRadius(params, age);
    const double speed = VortexTangentialVelocity(params.core_model, params.circulation, hn, r_c);
    const double end_factor = 0.5 * (1.0 + d / std::sqrt(d * d + hn * hn));
    // right vortex: vorticity along +x_S; left vortex: along -x_S
    v += side * speed * end_factor / hn * x_S_T.cross(h);
  }
  return v;
}

}  // namespace aar
