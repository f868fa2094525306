#include "core/drogue/docking_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aar {
namespace {

/// Radial distance below which a point counts as on the axis (its radial direction is then
/// taken as y_D) [m]: far below every length of the geometry.
constexpr double kOnAxis = 1e-12;
/// Samples of the shaft's parameter before the Newton refinement of its distance to
/// the rim circle [-]: 1/8 of the shaft between samples keeps one minimum per bracket for a shaft
/// up to a few rim radii long.
constexpr int kShaftSamples = 9;
/// Newton steps refining the shaft parameter at most [-]: from the best sample the safeguarded
/// iteration converges quadratically in three or four; a bisection of the bracket takes over
/// where a step would leave it, so 12 halve any bracket of 1/4 below 1e-4 at worst.
constexpr int kNewtonSteps = 12;
/// Change of the shaft parameter below which the Newton iteration stops [-]: the distance error
/// at a minimum is second order in it.
constexpr double kParameterTolerance = 1e-12;

/// sqrt(a^2 + b^2) without the overflow guard of std::hypot, which the geometry's lengths (metres)
/// do not need and which costs several times the root.
double Norm2(double a, double b) noexcept { return std::sqrt(a * a + b * b); }

/// A point of D in the meridional half-plane (x, rho) with its radial direction.
struct Meridional {
  double x = 0.0;
  double rho = 0.0;
  Vec3 e_rho = Vec3::UnitY();
};

Meridional ToMeridional(const Vec3& p_D) noexcept {
  Meridional m;
  m.x = p_D.x();
  m.rho = Norm2(p_D.y(), p_D.z());
  if (m.rho > kOnAxis) m.e_rho = Vec3(0.0, p_D.y() / m.rho, p_D.z() / m.rho);
  return m;
}

/// The D point at axial x and radius rho along e_rho.
Vec3 FromMeridional(double x, double rho, const Vec3& e_rho) noexcept {
  return Vec3(x, 0.0, 0.0) + rho * e_rho;
}

/// The D direction of a meridional direction (n_x, n_rho).
Vec3 DirectionFromMeridional(double n_x, double n_rho, const Vec3& e_rho) noexcept {
  return Vec3(n_x, 0.0, 0.0) + n_rho * e_rho;
}

/// Distance of point p to the rim circle (x_r, R about the x axis) and the circle point nearest.
struct CircleDistance {
  double distance = 0.0;
  Vec3 circle_point_D = Vec3::Zero();
};

CircleDistance DistanceToRimCircle(const BasketGeometry& b, const Vec3& p_D) noexcept {
  const Meridional m = ToMeridional(p_D);
  CircleDistance out;
  out.distance = Norm2(m.x - b.rim_x(), m.rho - b.rim_radius);
  out.circle_point_D = FromMeridional(b.rim_x(), b.rim_radius, m.e_rho);
  return out;
}

/// The rim against a capsule of radius `radius` along the segment a -> b (a sphere when a == b).
FeatureProximity SegmentRimProximity(const BasketGeometry& b, double radius, const Vec3& a_D,
                                     const Vec3& b_D, ProbePart part) noexcept {
  const Vec3 ab = b_D - a_D;
  auto point = [&](double t) { return Vec3(a_D + t * ab); };
  auto distance = [&](double t) { return DistanceToRimCircle(b, point(t)).distance; };
  double t_best = 0.0;
  if (ab.squaredNorm() > 0.0) {
    // samples, then a Newton refinement in the bracket around the best sample
    double d_best = std::numeric_limits<double>::infinity();
    int i_best = 0;
    for (int i = 0; i < kShaftSamples; ++i) {
      const double d = distance(static_cast<double>(i) / (kShaftSamples - 1));
      if (d < d_best) {
        d_best = d;
        i_best = i;
      }
    }
    // safeguarded Newton on g(t) = d(t)^2 / 2 in the bracket around the best sample: with p(t)
    // = a + t ab, rho its distance from the axis, g' = (x - x_r) ab_x + (rho - R) rho' and
    // g'' = ab_x^2 + rho'^2 + (rho - R) rho'', rho' = (y ab_y + z ab_z) / rho,
    // rho'' = (ab_y^2 + ab_z^2 - rho'^2) / rho; a step that leaves the bracket (or a point on the
    // axis, or g'' <= 0) bisects it on the sign of g'
    double lo = std::max(0.0, static_cast<double>(i_best - 1) / (kShaftSamples - 1));
    double hi = std::min(1.0, static_cast<double>(i_best + 1) / (kShaftSamples - 1));
    double t = static_cast<double>(i_best) / (kShaftSamples - 1);
    const double ab_radial2 = ab.y() * ab.y() + ab.z() * ab.z();
    for (int k = 0; k < kNewtonSteps; ++k) {
      const Vec3 p = point(t);
      const double rho = Norm2(p.y(), p.z());
      double next = 0.5 * (lo + hi);
      if (rho > kOnAxis) {
        const double rho1 = (p.y() * ab.y() + p.z() * ab.z()) / rho;
        const double rho2 = (ab_radial2 - rho1 * rho1) / rho;
        const double g1 = (p.x() - b.rim_x()) * ab.x() + (rho - b.rim_radius) * rho1;
        const double g2 = ab.x() * ab.x() + rho1 * rho1 + (rho - b.rim_radius) * rho2;
        if (g1 > 0.0) {
          hi = t;
        } else {
          lo = t;
        }
        const double newton = g2 > 0.0 ? t - g1 / g2 : next;
        next = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
      }
      const bool converged = std::abs(next - t) <= kParameterTolerance;
      t = next;
      if (converged || !(hi - lo > kParameterTolerance)) break;
    }
    t_best = t;
    // the sampled minimum may sit at an end of [0, 1], which the bracket keeps
    for (const double t_end : {0.0, 1.0}) {
      if (distance(t_end) < distance(t_best)) t_best = t_end;
    }
  }
  const Vec3 p = point(t_best);
  const CircleDistance cd = DistanceToRimCircle(b, p);
  FeatureProximity out;
  out.feature = BasketFeature::kRim;
  out.part = part;
  out.gap = cd.distance - radius - b.rim_tube_radius;
  out.probe_point_D = p;
  if (cd.distance > kOnAxis) {
    out.normal_D = (p - cd.circle_point_D) / cd.distance;
  } else {
    out.normal_D = -Vec3::UnitX();  // on the tube's centre line: push aft, out of the basket
  }
  out.point_D = cd.circle_point_D + b.rim_tube_radius * out.normal_D;
  return out;
}

/// The rim against the tip sphere about c and the shaft capsule from c to rear: the nearer.
FeatureProximity ProbeSegmentRim(const BasketGeometry& b, const ProbeGeometry& probe,
                                 const Vec3& c_D, const Vec3& rear_D) noexcept {
  FeatureProximity tip = SegmentRimProximity(b, probe.tip_radius, c_D, c_D, ProbePart::kTip);
  // the shaft only when it can come nearer than the tip: its distance changes by at most half
  // its length from its midpoint (a distance is 1-Lipschitz)
  const Vec3 mid = 0.5 * (c_D + rear_D);
  const double reach = 0.5 * (rear_D - c_D).norm();
  const double mid_gap =
      DistanceToRimCircle(b, mid).distance - reach - probe.shaft_radius - b.rim_tube_radius;
  if (!(mid_gap < tip.gap)) return tip;
  const FeatureProximity shaft =
      SegmentRimProximity(b, probe.shaft_radius, c_D, rear_D, ProbePart::kShaft);
  return shaft.gap < tip.gap ? shaft : tip;
}

/// The smallest gap of the probe (tip about c, shaft from c to rear) to any surface.
double SegmentClearance(const BasketGeometry& b, const ProbeGeometry& probe, const Vec3& c_D,
                        const Vec3& rear_D) noexcept {
  const TipShellCandidates shell = TipShellProximity(b, probe.tip_radius, c_D, 0);
  double gap = ProbeSegmentRim(b, probe, c_D, rear_D).gap;
  for (const FeatureProximity* f : {&shell.canopy, &shell.throat, &shell.seat}) {
    if (f->feature != BasketFeature::kNone) gap = std::min(gap, f->gap);
  }
  return gap;
}

}  // namespace

const char* CheckProbeGeometry(const ProbeGeometry& p) noexcept {
  if (!p.tip_R.allFinite()) return "probe tip position is not finite";
  if (!(std::abs(p.axis_R.norm() - 1.0) < 1e-9)) return "probe axis is not a unit vector";
  if (!(p.tip_radius > 0.0)) return "probe tip radius must be > 0 m";
  if (!(p.shaft_radius > 0.0 && p.shaft_radius <= p.tip_radius)) {
    return "probe shaft radius must be in (0, tip radius] m";
  }
  if (!(p.shaft_length >= 0.0 && std::isfinite(p.shaft_length))) {
    return "probe shaft length must be >= 0 m";
  }
  return "";
}

const char* CheckBasketGeometry(const BasketGeometry& b, double tip_radius) noexcept {
  if (!(b.rim_radius > 0.0 && std::isfinite(b.rim_radius))) return "rim radius must be > 0 m";
  if (!(b.rim_tube_radius > 0.0)) return "rim tube radius must be > 0 m";
  if (!(b.canopy_depth > 0.0 && std::isfinite(b.canopy_depth))) {
    return "canopy depth must be > 0 m";
  }
  if (!(b.throat_depth > 0.0 && std::isfinite(b.throat_depth))) {
    return "throat depth must be > 0 m";
  }
  if (!(b.throat_radius > tip_radius)) return "throat radius must exceed the probe tip radius";
  if (!(b.throat_radius + b.rim_tube_radius < b.rim_radius)) {
    return "throat radius plus rim tube radius must be below the rim radius";
  }
  if (!(b.capture_radius >= 0.0 && b.capture_radius <= b.throat_radius - tip_radius)) {
    return "capture radius must be in [0, throat radius - probe tip radius] m";
  }
  return "";
}

const char* BasketFeatureName(BasketFeature feature) noexcept {
  switch (feature) {
    case BasketFeature::kNone:
      return "none";
    case BasketFeature::kRim:
      return "rim";
    case BasketFeature::kCanopy:
      return "canopy";
    case BasketFeature::kThroat:
      return "throat";
    case BasketFeature::kSeat:
      return "seat";
  }
  return "none";
}

TipShellCandidates TipShellProximity(const BasketGeometry& b, double r_p, const Vec3& c_D,
                                     int canopy_side) noexcept {
  const Meridional m = ToMeridional(c_D);
  TipShellCandidates out;
  const double x_e = -b.throat_depth;  // throat entrance
  // canopy: the cone from the throat entrance A towards the rim circle B, ending where it meets
  // the rim tube's surface; a two-sided thin shell
  {
    const double ax = x_e;
    const double arho = b.throat_radius;
    const double full_dx = b.rim_x() - ax;
    const double full_drho = b.rim_radius - arho;
    const double full = Norm2(full_dx, full_drho);
    const double shorten = 1.0 - b.rim_tube_radius / full;
    const double dx = shorten * full_dx;
    const double drho = shorten * full_drho;
    const double len2 = dx * dx + drho * drho;
    const double len = std::sqrt(len2);
    const double n_x = drho / len;  // outward normal: forward and away from the axis
    const double n_rho = -dx / len;
    const double px = m.x - ax;
    const double prho = m.rho - arho;
    const double t = std::clamp((px * dx + prho * drho) / len2, 0.0, 1.0);
    const double qx = ax + t * dx;
    const double qrho = arho + t * drho;
    const double sigma = px * n_x + prho * n_rho;  // signed distance to the cone's line
    FeatureProximity& f = out.canopy;
    f.feature = BasketFeature::kCanopy;
    f.part = ProbePart::kTip;
    f.probe_point_D = c_D;
    f.point_D = FromMeridional(qx, qrho, m.e_rho);
    const int side = canopy_side != 0 ? canopy_side : (sigma >= 0.0 ? 1 : -1);
    f.canopy_side = side;
    if (t > 0.0 && t < 1.0) {
      // interior of the cone: the side decides, so a deep penetration keeps pushing back
      f.gap = side * sigma - r_p;
      f.normal_D = DirectionFromMeridional(side * n_x, side * n_rho, m.e_rho);
    } else {
      // beyond an end: the distance to the edge circle (a rounded edge)
      const double ex = m.x - qx;
      const double erho = m.rho - qrho;
      const double d = Norm2(ex, erho);
      f.gap = d - r_p;
      f.normal_D = d > kOnAxis ? DirectionFromMeridional(ex / d, erho / d, m.e_rho)
                               : DirectionFromMeridional(side * n_x, side * n_rho, m.e_rho);
    }
  }
  // throat bore and seat: only from inside the throat (the coupling body is not a surface
  // from outside); a tip centre up to r_p beyond the bore radius is a deep penetration
  if (m.x >= x_e && m.x <= r_p && m.rho < b.throat_radius + r_p) {
    FeatureProximity& f = out.throat;
    f.feature = BasketFeature::kThroat;
    f.part = ProbePart::kTip;
    f.gap = b.throat_radius - m.rho - r_p;
    f.normal_D = -m.e_rho;
    f.point_D = FromMeridional(m.x, b.throat_radius, m.e_rho);
    f.probe_point_D = c_D;
  }
  if (m.x >= x_e && m.rho <= b.throat_radius) {
    FeatureProximity& f = out.seat;
    f.feature = BasketFeature::kSeat;
    f.part = ProbePart::kTip;
    f.gap = -m.x;  // the seat face at x = r_p, the sphere's front at x + r_p
    f.normal_D = -Vec3::UnitX();
    f.point_D = FromMeridional(r_p, m.rho, m.e_rho);
    f.probe_point_D = c_D;
  }
  return out;
}

FeatureProximity ProbeRimProximity(const BasketGeometry& b, const ProbeGeometry& probe,
                                   const Vec3& c_D, const Vec3& axis_D) noexcept {
  return ProbeSegmentRim(b, probe, c_D, c_D - probe.shaft_length * axis_D);
}

double ProbeClearance(const BasketGeometry& b, const ProbeGeometry& probe, const Vec3& c_D,
                      const Vec3& axis_D) noexcept {
  return SegmentClearance(b, probe, c_D, c_D - probe.shaft_length * axis_D);
}

SweptProbeResult SweptProbe(const BasketGeometry& b, const ProbeGeometry& probe, const Vec3& c0_D,
                            const Vec3& rear0_D, const Vec3& c1_D, const Vec3& rear1_D,
                            double margin) noexcept {
  SweptProbeResult out;
  // every point of the segment moves linearly between its end points, so by at most the larger
  // end displacement per unit of the path parameter
  const double rate = std::max((c1_D - c0_D).norm(), (rear1_D - rear0_D).norm());
  double t = 0.0;
  for (int k = 0; k < kMaxSweepIterations; ++k) {
    out.iterations = k + 1;
    const Vec3 c = c0_D + t * (c1_D - c0_D);
    const Vec3 rear = rear0_D + t * (rear1_D - rear0_D);
    const double gap = SegmentClearance(b, probe, c, rear);
    if (!(gap > margin)) {  // NaN counts as a hit: the caller integrates from here
      out.hit = true;
      out.fraction = t;
      return out;
    }
    if (!(rate > 0.0)) return out;  // at rest and clear
    t += (gap - margin) / rate;
    if (t >= 1.0) return out;
  }
  out.hit = true;  // not resolved: report where it stands (early, never late)
  out.fraction = t;
  return out;
}

}  // namespace aar
