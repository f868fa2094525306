#include "core/flow/slipstream.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"

namespace aar {
namespace {

using Complex = std::complex<double>;

/// \int_0^1 F(eta) 2 eta d eta over the blades (eta_h..1) by Simpson's rule in s, where
/// r* = 1 - s^2 removes the square-root end point of g (the integrand is smooth in s).
template <class F>
double AreaMean(double hub_fraction, F&& f) {
  constexpr int kIntervals = 512;  // even; smooth integrand: Simpson error ~ 1e-12
  const double h = 1.0 / kIntervals;
  double sum = 0.0;
  for (int k = 0; k <= kIntervals; ++k) {
    const double s = k * h;
    const double r_star = 1.0 - s * s;
    const double eta = hub_fraction + (1.0 - hub_fraction) * r_star;
    const double integrand = f(eta) * 2.0 * eta * (1.0 - hub_fraction) * 2.0 * s;
    const double w = (k == 0 || k == kIntervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    sum += w * integrand;
  }
  return sum * h / 3.0;
}

/// sinh(x)/x for complex x, accurate near 0.
Complex Sinhc(Complex x) noexcept {
  if (std::abs(x) < 1e-4) return 1.0 + x * x / 6.0;
  return std::sinh(x) / x;
}

/// Smooth step 0 -> 1 for x from -1 to 1 (C1).
double SmoothStep(double x) noexcept {
  if (x <= -1.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double y = 0.5 * (x + 1.0);
  return y * y * (3.0 - 2.0 * y);
}

/// Incidence of the shaft (aft along -x_T) to the free stream as z_0 = theta_y + i theta_z.
Complex ShaftIncidence(const FreeStreamAxes& axes) noexcept {
  const Vec3 aft_shaft = -Vec3::UnitX();
  return {aft_shaft.dot(axes.y_S_T), aft_shaft.dot(axes.z_S_T)};
}

}  // namespace

PropellerSlipstream MakePropellerSlipstream(const PropellerSpec& spec, double density,
                                            double airspeed) {
  PropellerSlipstream p;
  p.p_T_hub = spec.p_T_hub;
  p.radius = 0.5 * spec.diameter;
  p.hub_fraction = spec.hub_radius / p.radius;
  p.airspeed = airspeed;
  p.density = density;
  p.thrust =
      spec.thrust > 0.0 ? spec.thrust : spec.propulsive_efficiency * spec.shaft_power / airspeed;
  p.rotation_rate = spec.rotation_rate;
  p.torque = spec.shaft_power / p.rotation_rate;
  p.spin_forward = spec.rotation == RotationSense::kClockwise ? 1.0 : -1.0;
  if (!(p.thrust > 0.0) || !(airspeed > 0.0) || !(density > 0.0) || !(p.hub_fraction < 1.0)) {
    throw ConfigError("propeller slipstream: thrust " + std::to_string(p.thrust) + " N, airspeed " +
                      std::to_string(airspeed) + " m/s, density " + std::to_string(density) +
                      " kg/m^3: all must be positive");
  }
  const double V = airspeed;
  const double area = std::numbers::pi * p.radius * p.radius;
  // step 1: momentum theory
  p.v_i = 0.5 * (-V + std::sqrt(V * V + 2.0 * p.thrust / (density * area)));
  // step 2: the shape's normalisation (closed form, Beta functions) and its mean square
  const double eh = p.hub_fraction;
  const double mean_raw = 2.0 * (1.0 - eh) * (eh * 4.0 / 15.0 + (1.0 - eh) * 16.0 / 105.0);
  p.profile_scale = 1.0 / mean_raw;
  p.profile_g2 =
      p.profile_scale * p.profile_scale * 2.0 * (1.0 - eh) * (eh / 12.0 + (1.0 - eh) / 20.0);
  const double g2 = p.profile_g2;
  const double b = V - 2.0 * p.v_i;
  p.u_wake = (-b + std::sqrt(b * b + 8.0 * g2 * p.v_i * V)) / (2.0 * g2);
  p.wake_radius = p.radius * std::sqrt((V + p.v_i) / (V + p.u_wake));
  // step 3: swirl scaled to the torque through the far wake
  const double omega = p.rotation_rate;
  const double flux_unit = AreaMean(eh, [&](double eta) {
    const double g = SlipstreamProfile(p, eta);
    const double u_d = p.v_i * g;
    return (V + p.u_wake * g) * 2.0 * u_d * (V + u_d) / omega;
  });
  const double wake_area = std::numbers::pi * p.wake_radius * p.wake_radius;
  p.swirl_scale = p.torque / (density * wake_area * flux_unit);
  // step 4: the rigid slice
  const double mass_flow = density * area * (V + p.v_i);
  p.spin_rate = 2.0 * p.torque / (mass_flow * p.wake_radius * p.wake_radius);
  p.tau = p.radius / (V + p.v_i);
  // a bound of the centre line's offset per unit incidence, for the quick rejection of points
  // far from the tube: |Phi| sampled densely to 60 tau (settled), with a 10 % margin
  const double s = -p.spin_forward;
  for (int k = 0; k <= 6000; ++k) {
    Complex phi, big_phi;
    SlipstreamAxisResponse(p, s, 0.01 * k * p.tau, &phi, &big_phi);
    p.offset_bound = std::max(p.offset_bound, 1.1 * (V + p.v_i) * std::abs(big_phi));
  }
  if (!std::isfinite(p.u_wake) || !std::isfinite(p.swirl_scale) || !std::isfinite(p.spin_rate)) {
    throw ConfigError("propeller slipstream: non-finite model constants");
  }
  return p;
}

SlipstreamParams MakeSlipstreamParams(std::span<const PropellerSpec> propellers, double density,
                                      double airspeed) {
  if (propellers.size() > static_cast<std::size_t>(kMaxPropellers)) {
    throw ConfigError("propeller slipstream: " + std::to_string(propellers.size()) +
                      " propellers, at most " + std::to_string(kMaxPropellers));
  }
  SlipstreamParams params;
  for (const PropellerSpec& prop : propellers) {
    params.propeller[static_cast<std::size_t>(params.count++)] =
        MakePropellerSlipstream(prop, density, airspeed);
  }
  return params;
}

double SlipstreamProfile(const PropellerSlipstream& p, double eta) noexcept {
  if (eta <= p.hub_fraction || eta >= 1.0) return 0.0;
  const double r_star = (eta - p.hub_fraction) / (1.0 - p.hub_fraction);
  return p.profile_scale * r_star * std::sqrt(1.0 - r_star);
}

double SlipstreamMeanAxial(const PropellerSlipstream& p, double xi) noexcept {
  const double sigma = xi / std::sqrt(xi * xi + p.radius * p.radius);
  const double ahead = sigma > 0.0 ? sigma * sigma : 0.0;
  return p.v_i * (1.0 + sigma) + (p.u_wake - 2.0 * p.v_i) * ahead;
}

double SlipstreamTubeRadius(const PropellerSlipstream& p, double xi) noexcept {
  return p.radius * std::sqrt((p.airspeed + p.v_i) / (p.airspeed + SlipstreamMeanAxial(p, xi)));
}

double SlipstreamSwirlMoment(const PropellerSlipstream& p, double eta) noexcept {
  const double u_d = p.v_i * SlipstreamProfile(p, eta);
  return p.swirl_scale * 2.0 * u_d * (p.airspeed + u_d) / p.rotation_rate;
}

void SlipstreamAxisResponse(const PropellerSlipstream& p, double s, double t, Complex* phi,
                            Complex* big_phi) noexcept {
  // z'' + 2 beta z' + k z = 0, beta = 1/tau - i s omega_s, k = 1/tau^2, z(0) = 1, z'(0) = 0
  const Complex beta(1.0 / p.tau, -s * p.spin_rate);
  const double k = 1.0 / (p.tau * p.tau);
  const Complex mu = std::sqrt(beta * beta - k);  // principal root: Re(mu) >= 0
  Complex value, rate;
  if (std::abs(mu * t) < 1.0) {
    // near the double root: the sinh(x)/x form, free of 1/mu
    const Complex decay = std::exp(-beta * t);
    const Complex sc = Sinhc(mu * t);
    value = decay * (std::cosh(mu * t) + beta * t * sc);
    rate = -k * t * decay * sc;
  } else {
    // both roots -beta +- mu have negative real parts: no overflow for large t
    const Complex e1 = std::exp((mu - beta) * t);
    const Complex e2 = std::exp((-mu - beta) * t);
    value = 0.5 * ((1.0 + beta / mu) * e1 + (1.0 - beta / mu) * e2);
    rate = -0.5 * k / mu * (e1 - e2);
  }
  *phi = value;
  // integrate the equation once: Phi = (2 beta (1 - phi) - phi') / k
  *big_phi = (2.0 * beta * (1.0 - value) - rate) / k;
}

namespace {

/// The slice's axis incidence z and the centre-line offset (complex, in y_A + i z_A) at `xi`.
void AxisAt(const PropellerSlipstream& p, Complex z0, double xi, Complex* z,
            Complex* offset) noexcept {
  if (xi <= 0.0 || z0 == Complex(0.0, 0.0)) {
    *z = z0;
    *offset = z0 * xi;
    return;
  }
  const double u_c = p.airspeed + p.v_i;
  Complex phi, big_phi;
  SlipstreamAxisResponse(p, -p.spin_forward, xi / u_c, &phi, &big_phi);
  *z = z0 * phi;
  *offset = z0 * u_c * big_phi;
}

}  // namespace

Vec3 SlipstreamCentreLine(const PropellerSlipstream& p, const FreeStreamAxes& axes,
                          double xi) noexcept {
  Complex z, offset;
  AxisAt(p, ShaftIncidence(axes), xi, &z, &offset);
  return p.p_T_hub + xi * axes.x_S_T + offset.real() * axes.y_S_T + offset.imag() * axes.z_S_T;
}

namespace {

/// What PropellerSlipstreamVelocity needs of a propeller and the axes besides the point.
struct PropellerReach {
  Complex z0;        // shaft incidence
  double widest;     // the widest tube, R sqrt((V + v_i)/V) [m]
  double incidence;  // |z0| [-]
};

PropellerReach ReachOf(const PropellerSlipstream& p, const FreeStreamAxes& axes) noexcept {
  const Complex z0 = ShaftIncidence(axes);
  return {z0, p.radius * std::sqrt((p.airspeed + p.v_i) / p.airspeed), std::abs(z0)};
}

Vec3 PropellerVelocityWithReach(const PropellerSlipstream& p, const FreeStreamAxes& axes,
                                const PropellerReach& reach_of, const Vec3& p_T) noexcept {
  const Vec3 rel = p_T - p.p_T_hub;
  const double xi = rel.dot(axes.x_S_T);
  const Complex z0 = reach_of.z0;
  // quick rejection: farther from the straight line than the widest tube plus the largest
  // offset (the tube is widest far ahead, R sqrt((V + v_i)/V); ahead the axis runs along the
  // shaft, offset |z0| |xi|)
  const double reach = reach_of.widest + reach_of.incidence * (xi > 0.0 ? p.offset_bound : -xi);
  if ((rel - xi * axes.x_S_T).squaredNorm() > reach * reach) return Vec3::Zero();
  Complex z, offset;
  AxisAt(p, z0, xi, &z, &offset);
  // radial vector in the cross-flow plane, from the centre line to the point
  const Vec3 q = rel - xi * axes.x_S_T - offset.real() * axes.y_S_T - offset.imag() * axes.z_S_T;
  const double r = q.norm();
  const double r_t = SlipstreamTubeRadius(p, xi);
  if (!(r < r_t)) return Vec3::Zero();
  const double eta = r / r_t;
  const Vec3 n = (axes.x_S_T + z.real() * axes.y_S_T + z.imag() * axes.z_S_T).normalized();
  Vec3 v = SlipstreamMeanAxial(p, xi) * SlipstreamProfile(p, eta) * n;
  if (r > 0.0) {
    const double ramp = SmoothStep(xi / (kSwirlRampHalfLength * p.radius));
    const double v_theta = ramp * SlipstreamSwirlMoment(p, eta) / r;
    // the slipstream turns with the propeller: angular velocity along spin_forward x_T, which
    // is -spin_forward along the aft axis n
    v += -p.spin_forward * v_theta / r * n.cross(q);
  }
  return v;
}

}  // namespace

Vec3 PropellerSlipstreamVelocity(const PropellerSlipstream& p, const FreeStreamAxes& axes,
                                 const Vec3& p_T) noexcept {
  return PropellerVelocityWithReach(p, axes, ReachOf(p, axes), p_T);
}

Vec3 SlipstreamVelocity(const SlipstreamParams& params, const FreeStreamAxes& axes,
                        const Vec3& p_T) noexcept {
  Vec3 v = Vec3::Zero();
  for (int i = 0; i < params.count; ++i) {
    v += PropellerSlipstreamVelocity(params.propeller[static_cast<std::size_t>(i)], axes, p_T);
  }
  return v;
}

void SlipstreamVelocities(const SlipstreamParams& params, const FreeStreamAxes& axes,
                          std::span<const Vec3> p_T, std::span<Vec3> v) noexcept {
  if (v.size() != p_T.size()) return;
  std::array<PropellerReach, kMaxPropellers> reach{};
  for (int i = 0; i < params.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    reach[k] = ReachOf(params.propeller[k], axes);
  }
  for (std::size_t j = 0; j < p_T.size(); ++j) {
    Vec3 sum = Vec3::Zero();
    for (int i = 0; i < params.count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const PropellerSlipstream& p = params.propeller[k];
      // the quick rejection of PropellerVelocityWithReach, here without the call
      const Vec3 rel = p_T[j] - p.p_T_hub;
      const double xi = rel.dot(axes.x_S_T);
      const double limit = reach[k].widest + reach[k].incidence * (xi > 0.0 ? p.offset_bound : -xi);
      if ((rel - xi * axes.x_S_T).squaredNorm() > limit * limit) continue;
      sum += PropellerVelocityWithReach(p, axes, reach[k], p_T[j]);
    }
    v[j] = sum;
  }
}

}  // namespace aar
