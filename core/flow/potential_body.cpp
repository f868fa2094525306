#include "core/flow/potential_body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Dense>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"

namespace aar {
namespace {

constexpr double kFourPi = 4.0 * std::numbers::pi;
/// Largest Mach number of the linearised model [-].
constexpr double kMaxMach = 0.7;
/// Largest angle of attack or sideslip of the model [rad].
constexpr double kMaxAngle = 15.0 * kDegToRad;
/// Second-difference penalty relative to the largest influence coefficient [-]: small enough
/// not to change a smooth solution, large enough to damp the odd-even mode of the axial
/// singularity method.
constexpr double kSmoothing = 1e-3;
/// Control points per segment [-].
constexpr int kControlPerSegment = 3;
/// Vortex core radius as a fraction of the mean chord S/b [-].
constexpr double kCoreFraction = 0.1;

/// Radial distance below which a point counts as on the axis [m].
constexpr double kOnAxis = 1e-12;
/// Meridians sampled for the mean surface value inside the body [-]: an even count >= 4 makes
/// the mean of the first and second harmonics in theta (the source's radial and the doublets'
/// crossflow terms) exact; 16 also averages the wing's smooth theta dependence.
constexpr int kThetaSamples = 16;
/// Radius of the zone about each end of the source line, in segment lengths [-]: inside it
/// the constant-strength end segment's 1/distance singularity dominates the field.
constexpr double kTipZoneSegments = 1.0;

/// (t_a/R_a - t_b/R_b)/r^2 = int ds/rho^3 over a segment, stable for small r off the segment.
double SegmentI(double ta, double tb, double r) noexcept {
  const double r2 = r * r;
  const double ra = std::sqrt(ta * ta + r2);
  const double rb = std::sqrt(tb * tb + r2);
  if (ta * tb > 0.0) {
    const double s = ta > 0.0 ? 1.0 : -1.0;
    return s * (1.0 / (rb * (rb + std::abs(tb))) - 1.0 / (ra * (ra + std::abs(ta))));
  }
  return (ta / ra - tb / rb) / r2;
}

/// r dI/dr for a segment, stable for small r off the segment.
double SegmentRDIdr(double ta, double tb, double r) noexcept {
  const double r2 = r * r;
  auto big_r = [&](double t) { return std::sqrt(t * t + r2); };
  if (ta * tb > 0.0) {
    auto h = [&](double t) {
      const double s = t > 0.0 ? 1.0 : -1.0;
      const double rr = big_r(t);
      const double at = std::abs(t);
      return s * (at / (rr * rr * rr) - 2.0 / (rr * (rr + at)));
    };
    return -(h(ta) - h(tb));
  }
  auto g = [&](double t) {
    const double rr = big_r(t);
    return t * (2.0 * t * t + 3.0 * r2) / (rr * rr * rr);
  };
  return -(g(ta) - g(tb)) / r2;
}

/// Velocity of a straight vortex segment from a to b with circulation gamma and core radius rc
/// (Katz & Plotkin eq. 10.115 with a regularised denominator).
Vec3 SegmentVortex(const Vec3& p, const Vec3& a, const Vec3& b, double gamma, double rc) noexcept {
  const Vec3 r1 = p - a;
  const Vec3 r2 = p - b;
  const Vec3 r0 = b - a;
  const Vec3 cross = r1.cross(r2);
  const double n1 = r1.norm();
  const double n2 = r2.norm();
  if (n1 < kOnAxis || n2 < kOnAxis) return Vec3::Zero();
  const double denominator = cross.squaredNorm() + rc * rc * r0.squaredNorm();
  if (denominator <= 0.0) return Vec3::Zero();
  return gamma / kFourPi * cross / denominator * r0.dot(r1 / n1 - r2 / n2);
}

/// Velocity of a semi-infinite vortex starting at a, running along unit d to infinity.
Vec3 SemiInfiniteVortex(const Vec3& p, const Vec3& a, const Vec3& d, double gamma,
                        double rc) noexcept {
  const Vec3 r = p - a;
  const double n = r.norm();
  if (n < kOnAxis) return Vec3::Zero();
  const Vec3 cross = d.cross(r);
  return gamma / kFourPi * cross / (cross.squaredNorm() + rc * rc) * (1.0 + d.dot(r) / n);
}

/// Fritsch-Carlson monotone cubic slopes at the stations.
std::vector<double> MonotoneSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> delta(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) delta[i] = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
  std::vector<double> m(n);
  m[0] = delta[0];
  m[n - 1] = delta[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (delta[i - 1] * delta[i] <= 0.0) {
      m[i] = 0.0;
    } else {
      // weighted harmonic mean (Fritsch & Butland), monotone by construction
      const double h0 = x[i] - x[i - 1];
      const double h1 = x[i + 1] - x[i];
      const double w1 = 2.0 * h1 + h0;
      const double w2 = h1 + 2.0 * h0;
      m[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
    }
  }
  return m;
}

}  // namespace

void ReceiverGeometry::Validate(const std::string& origin) const {
  auto fail = [&](const std::string& key, const std::string& problem) {
    return InputError(origin + ": " + key + ": " + problem);
  };
  if (!std::isfinite(nose_x_m)) throw fail("nose_x_m", "must be finite");
  if (!std::isfinite(axis_z_m)) throw fail("axis_z_m", "must be finite");
  if (fuselage.size() < 3) throw fail("fuselage", "needs at least 3 stations");
  for (std::size_t i = 0; i < fuselage.size(); ++i) {
    const FuselageStation& s = fuselage[i];
    const std::string key = "fuselage[" + std::to_string(i) + "]";
    if (!std::isfinite(s.distance_aft_m) || !std::isfinite(s.radius_m)) {
      throw fail(key, "non-finite value");
    }
    if (i == 0 && s.distance_aft_m != 0.0) throw fail(key, "the first station is the nose (0 m)");
    if (i > 0 && !(s.distance_aft_m > fuselage[i - 1].distance_aft_m)) {
      throw fail(key, "distances aft must be strictly increasing");
    }
    const bool end = i == 0 || i + 1 == fuselage.size();
    if (end && s.radius_m != 0.0)
      throw fail(key, "the body must be closed (radius 0 at both ends)");
    if (!end && !(s.radius_m > 0.0)) throw fail(key, "radius must be positive between the ends");
  }
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const LiftingSurfaceGeometry& w = surfaces[i];
    const std::string key = "lifting_surfaces[" + std::to_string(i) + "]";
    if (!(w.span_m > 0.0) || !std::isfinite(w.span_m)) throw fail(key + ".span_m", "must be > 0");
    if (!(w.area_m2 > 0.0) || !std::isfinite(w.area_m2))
      throw fail(key + ".area_m2", "must be > 0");
    if (!std::isfinite(w.root_quarter_chord_x_m) || !std::isfinite(w.z_m)) {
      throw fail(key, "non-finite position");
    }
    if (!(std::abs(w.quarter_chord_sweep_rad) < 1.3) || !(std::abs(w.half_chord_sweep_rad) < 1.3)) {
      throw fail(key, "sweep must be within +-75 deg");
    }
    if (!(std::abs(w.zero_lift_alpha_rad) < 0.35)) {
      throw fail(key + ".zero_lift_alpha_deg", "must be within +-20 deg");
    }
    if (!(w.section_lift_slope_per_rad > 0.0) || !(w.section_lift_slope_per_rad < 10.0)) {
      throw fail(key + ".section_lift_slope_per_rad", "must be in (0, 10)");
    }
    if (w.horseshoes < 1 || w.horseshoes > 400) {
      throw fail(key + ".horseshoes", "must be in [1, 400]");
    }
  }
}

double LiftCurveSlope(double aspect_ratio, double half_chord_sweep_rad, double mach,
                      double section_lift_slope_per_rad) noexcept {
  const double b2 = 1.0 - mach * mach;
  const double kappa = section_lift_slope_per_rad / (2.0 * std::numbers::pi);
  const double tan_sweep = std::tan(half_chord_sweep_rad);
  const double a = aspect_ratio;
  return 2.0 * std::numbers::pi * a /
         (2.0 + std::sqrt(a * a * b2 / (kappa * kappa) * (1.0 + tan_sweep * tan_sweep / b2) + 4.0));
}

PotentialBody::PotentialBody(const ReceiverGeometry& geometry,
                             const ReceiverFlightCondition& condition, int segments) {
  geometry.Validate(geometry.name.empty() ? "receiver geometry" : geometry.name);
  std::ostringstream where;
  where << "flight condition V " << condition.airspeed << " m/s, alpha "
        << condition.alpha * kRadToDeg << " deg, beta " << condition.beta * kRadToDeg
        << " deg, Mach " << condition.mach;
  if (!(condition.airspeed > 0.0) || !std::isfinite(condition.airspeed)) {
    throw InputError(where.str() + ": airspeed must be positive");
  }
  if (!(condition.mach >= 0.0 && condition.mach <= kMaxMach)) {
    throw InputError(where.str() + ": Mach number outside [0, 0.7] of the linearised model");
  }
  if (!(std::abs(condition.alpha) <= kMaxAngle && std::abs(condition.beta) <= kMaxAngle)) {
    throw InputError(where.str() + ": alpha and beta must be within +-15 deg (attached flow)");
  }
  if (segments < 4 || segments > 1000) throw InputError("segments must be in [4, 1000]");

  // free stream and the compressibility transform
  const double v = condition.airspeed;
  const double ca = std::cos(condition.alpha);
  const double sa = std::sin(condition.alpha);
  const double cb = std::cos(condition.beta);
  const double sb = std::sin(condition.beta);
  u_inf_R_ = -v * Vec3(ca * cb, sb, sa * cb);
  beta_m_ = std::sqrt(1.0 - condition.mach * condition.mach);
  axis_z_ = geometry.axis_z_m;

  // fuselage radius as a monotone cubic in x of R (increasing x: tail to nose)
  for (auto it = geometry.fuselage.rbegin(); it != geometry.fuselage.rend(); ++it) {
    station_x_.push_back(geometry.nose_x_m - it->distance_aft_m);
    station_r_.push_back(it->radius_m);
  }
  station_slope_ = MonotoneSlopes(station_x_, station_r_);
  nose_x_ = station_x_.back();
  tail_x_ = station_x_.front();

  // singularity segments along the axis, in transformed x' = x / beta_m
  const auto n = static_cast<std::size_t>(segments);
  const double length = nose_x_ - tail_x_;
  tip_zone_ = kTipZoneSegments * length / static_cast<double>(n);
  segments_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    segments_[j].a = (tail_x_ + length * static_cast<double>(j) / static_cast<double>(n)) / beta_m_;
    segments_[j].b =
        (tail_x_ + length * static_cast<double>(j + 1) / static_cast<double>(n)) / beta_m_;
  }

  // influence matrices of unit sources (axial problem) and unit +y doublets (crossflow problem)
  const std::size_t m = kControlPerSegment * n;
  Eigen::MatrixXd a_src(m + n - 2, n);
  Eigen::MatrixXd a_dbl(m + n - 2, n);
  Eigen::VectorXd rhs_src = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m + n - 2));
  Eigen::VectorXd rhs_dbl = rhs_src;
  const double u_axial_t = u_inf_R_.x() / beta_m_;  // transformed axial free stream [m/s]
  for (std::size_t k = 0; k < m; ++k) {
    const double xc = tail_x_ + length * (static_cast<double>(k) + 0.5) / static_cast<double>(m);
    const double rc = Radius(xc);
    const double slope_t = RadiusSlope(xc) * beta_m_;  // dr/dx'
    const double norm = std::sqrt(1.0 + slope_t * slope_t);
    const double xt = xc / beta_m_;
    for (std::size_t j = 0; j < n; ++j) {
      const double ta = xt - segments_[j].a;
      const double tb = xt - segments_[j].b;
      const double ra = std::sqrt(ta * ta + rc * rc);
      const double rb = std::sqrt(tb * tb + rc * rc);
      const double i_int = SegmentI(ta, tb, rc);
      // unit source: u_x = (1/Rb - 1/Ra)/4pi, u_r = r I / 4pi
      const double ux = (1.0 / rb - 1.0 / ra) / kFourPi;
      const double ur = rc * i_int / kFourPi;
      a_src(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) =
          (ur - slope_t * ux) / norm;
      // unit +y doublet at the meridian theta = 0 (y = r, z = 0): y_e = r
      const double didx = 1.0 / (ra * ra * ra) - 1.0 / (rb * rb * rb);
      const double rdidr = SegmentRDIdr(ta, tb, rc);
      const double dx = -(rc * didx) / kFourPi;
      const double dy = -(i_int + rdidr) / kFourPi;
      a_dbl(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) =
          (dy - slope_t * dx) / norm;
    }
    rhs_src(static_cast<Eigen::Index>(k)) = u_axial_t * slope_t / norm;
    rhs_dbl(static_cast<Eigen::Index>(k)) = -1.0 / norm;  // unit crossflow along +y
  }
  // second-difference penalty rows
  const double scale_src = a_src.topRows(static_cast<Eigen::Index>(m)).cwiseAbs().maxCoeff();
  const double scale_dbl = a_dbl.topRows(static_cast<Eigen::Index>(m)).cwiseAbs().maxCoeff();
  for (std::size_t j = 1; j + 1 < n; ++j) {
    const auto row = static_cast<Eigen::Index>(m + j - 1);
    a_src.row(row).setZero();
    a_dbl.row(row).setZero();
    for (int d = -1; d <= 1; ++d) {
      const auto col = static_cast<Eigen::Index>(static_cast<long>(j) + d);
      const double w = d == 0 ? -2.0 : 1.0;
      a_src(row, col) = kSmoothing * scale_src * w;
      a_dbl(row, col) = kSmoothing * scale_dbl * w;
    }
  }
  const Eigen::VectorXd sigma = a_src.colPivHouseholderQr().solve(rhs_src);
  const Eigen::VectorXd mu = a_dbl.colPivHouseholderQr().solve(rhs_dbl);
  for (std::size_t j = 0; j < n; ++j) {
    segments_[j].sigma = sigma(static_cast<Eigen::Index>(j));
    segments_[j].mu_y = mu(static_cast<Eigen::Index>(j)) * u_inf_R_.y();
    segments_[j].mu_z = mu(static_cast<Eigen::Index>(j)) * u_inf_R_.z();
  }

  // lifting surfaces: horseshoe vortices along the quarter chord, elliptic loading
  for (const LiftingSurfaceGeometry& w : geometry.surfaces) {
    const double aspect = w.span_m * w.span_m / w.area_m2;
    const double cl = LiftCurveSlope(aspect, w.half_chord_sweep_rad, condition.mach,
                                     w.section_lift_slope_per_rad) *
                      (condition.alpha - w.zero_lift_alpha_rad);
    lift_coefficients_.push_back(cl);
    const double gamma0 = 2.0 * v * w.area_m2 * cl / (std::numbers::pi * w.span_m);
    const double core = kCoreFraction * w.area_m2 / w.span_m;
    const double tan_sweep = std::tan(w.quarter_chord_sweep_rad);
    auto quarter_chord = [&](double y) {
      return Transformed(Vec3(w.root_quarter_chord_x_m - std::abs(y) * tan_sweep, y, w.z_m));
    };
    const Vec3 aft(-1.0, 0.0, 0.0);
    for (int j = 0; j < w.horseshoes; ++j) {
      const double y0 = w.span_m * (static_cast<double>(j) / w.horseshoes - 0.5);
      const double y1 = w.span_m * (static_cast<double>(j + 1) / w.horseshoes - 0.5);
      const double ym = 0.5 * (y0 + y1);
      const double gamma =
          gamma0 * std::sqrt(std::max(0.0, 1.0 - 4.0 * ym * ym / (w.span_m * w.span_m)));
      const Vec3 a = quarter_chord(y0);
      const Vec3 b = quarter_chord(y1);
      legs_.push_back({a, aft, true, -gamma, core});
      legs_.push_back({a, b, false, gamma, core});
      legs_.push_back({b, aft, true, gamma, core});
    }
  }
}

Vec3 PotentialBody::Transformed(const Vec3& p_R) const noexcept {
  return {p_R.x() / beta_m_, p_R.y(), p_R.z() - axis_z_};
}

double PotentialBody::Radius(double x_R) const noexcept {
  if (!(x_R > tail_x_ && x_R < nose_x_)) return 0.0;
  const auto it = std::upper_bound(station_x_.begin(), station_x_.end(), x_R);
  const auto i = static_cast<std::size_t>(it - station_x_.begin()) - 1;
  const double h = station_x_[i + 1] - station_x_[i];
  const double t = (x_R - station_x_[i]) / h;
  // cubic Hermite basis
  const double h00 = (1.0 + 2.0 * t) * (1.0 - t) * (1.0 - t);
  const double h10 = t * (1.0 - t) * (1.0 - t);
  const double h01 = t * t * (3.0 - 2.0 * t);
  const double h11 = t * t * (t - 1.0);
  return h00 * station_r_[i] + h10 * h * station_slope_[i] + h01 * station_r_[i + 1] +
         h11 * h * station_slope_[i + 1];
}

double PotentialBody::RadiusSlope(double x_R) const noexcept {
  if (!(x_R > tail_x_ && x_R < nose_x_)) return 0.0;
  const auto it = std::upper_bound(station_x_.begin(), station_x_.end(), x_R);
  const auto i = static_cast<std::size_t>(it - station_x_.begin()) - 1;
  const double h = station_x_[i + 1] - station_x_[i];
  const double t = (x_R - station_x_[i]) / h;
  const double d00 = 6.0 * t * t - 6.0 * t;
  const double d10 = 3.0 * t * t - 4.0 * t + 1.0;
  const double d01 = -d00;
  const double d11 = 3.0 * t * t - 2.0 * t;
  return (d00 * station_r_[i] + d01 * station_r_[i + 1]) / h + d10 * station_slope_[i] +
         d11 * station_slope_[i + 1];
}

Vec3 PotentialBody::SurfaceNormal_R(double x_R, double theta) const noexcept {
  const double slope = RadiusSlope(x_R);
  return Vec3(-slope, std::cos(theta), std::sin(theta)) / std::sqrt(1.0 + slope * slope);
}

Vec3 PotentialBody::SurfacePoint_R(double x_R, double theta) const noexcept {
  const double r = Radius(x_R);
  return {x_R, r * std::cos(theta), axis_z_ + r * std::sin(theta)};
}

Vec3 PotentialBody::BodyVelocityT(const Vec3& pt) const noexcept {
  const double x = pt.x();
  const double y = pt.y();
  const double z = pt.z();
  const double r = std::hypot(y, z);
  Vec3 u = Vec3::Zero();
  for (const Segment& s : segments_) {
    const double ta = x - s.a;
    const double tb = x - s.b;
    const double rr = std::max(r, kOnAxis);
    const double ra = std::sqrt(ta * ta + rr * rr);
    const double rb = std::sqrt(tb * tb + rr * rr);
    const double i_int = SegmentI(ta, tb, rr);
    // source: axial part and radial part r I (radial unit vector (0, y, z)/r)
    u.x() += s.sigma * (1.0 / rb - 1.0 / ra) / kFourPi;
    u.y() += s.sigma * y * i_int / kFourPi;
    u.z() += s.sigma * z * i_int / kFourPi;
    // doublets: -(1/4pi) [e I + (e.d)(dI/dx x + (r dI/dr) d / r^2)]
    const double ed = s.mu_y * y + s.mu_z * z;
    const double didx = 1.0 / (ra * ra * ra) - 1.0 / (rb * rb * rb);
    u.x() -= ed * didx / kFourPi;
    u.y() -= s.mu_y * i_int / kFourPi;
    u.z() -= s.mu_z * i_int / kFourPi;
    if (r > kOnAxis) {
      const double radial = ed * SegmentRDIdr(ta, tb, r) / (r * r) / kFourPi;
      u.y() -= radial * y;
      u.z() -= radial * z;
    }
  }
  return u;
}

Vec3 PotentialBody::Increment_R(const Vec3& p_R) const noexcept {
  const Vec3 pt = Transformed(p_R);
  Vec3 u = BodyVelocityT(pt);
  for (const VortexLeg& leg : legs_) {
    u += leg.semi_infinite
             ? SemiInfiniteVortex(pt, leg.start, leg.end_or_direction, leg.gamma, leg.core)
             : SegmentVortex(pt, leg.start, leg.end_or_direction, leg.gamma, leg.core);
  }
  // back from the transformed problem: u_x = phi'_x' / beta_m
  u.x() /= beta_m_;
  return u;
}

Vec3 PotentialBody::OutsideOrInside_R(const Vec3& p_R) const noexcept {
  const double r_body = Radius(p_R.x());
  const double dy = p_R.y();
  const double dz = p_R.z() - axis_z_;
  const double r = std::hypot(dy, dz);
  if (r >= r_body) return Increment_R(p_R);
  // inside (r < r_body, so r_body > 0): the mean over the meridians at this x, blended
  // linearly in r towards the surface value on the point's own meridian
  Vec3 mean = Vec3::Zero();
  for (int k = 0; k < kThetaSamples; ++k) {
    const double theta = 2.0 * std::numbers::pi * static_cast<double>(k) / kThetaSamples;
    mean += Increment_R(SurfacePoint_R(p_R.x(), theta));
  }
  mean /= static_cast<double>(kThetaSamples);
  if (r <= kOnAxis) return mean;
  const Vec3 own = Increment_R(SurfacePoint_R(p_R.x(), std::atan2(dz, dy)));
  return mean + (r / r_body) * (own - mean);
}

Vec3 PotentialBody::IncrementOrSurface_R(const Vec3& p_R) const noexcept {
  const Vec3 stagnation = -u_inf_R_;  // the air at rest relative to the body
  for (const double x_tip : {nose_x_, tail_x_}) {
    const Vec3 tip(x_tip, 0.0, axis_z_);
    const Vec3 d = p_R - tip;
    const double rho = d.norm();
    if (!(rho < tip_zone_)) continue;
    if (rho <= kOnAxis) return stagnation;
    // linear in the distance from the stagnation value at the tip to the model's value on
    // the zone's sphere along the same direction
    const Vec3 edge = tip + d * (tip_zone_ / rho);
    return stagnation + (rho / tip_zone_) * (OutsideOrInside_R(edge) - stagnation);
  }
  return OutsideOrInside_R(p_R);
}

}  // namespace aar
