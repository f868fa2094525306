#include "core/drogue/docking_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace aar {
namespace {

/// Newton steps of the scalar normal-impulse equation at most [-]: each halves the bracket at
/// worst (bisection fallback), so 80 steps resolve any impulse to round-off.
constexpr int kNormalIterations = 80;
/// Gauss-Seidel sweeps over the contacts of a sub-step at most [-]: one sliding contact converges
/// to round-off in three (the friction folded into the normal equation from the second on, the
/// third confirming), a few coupled ones in a handful.
constexpr int kGaussSeidelSweeps = 8;
/// Relative change of every impulse below which the sweeps stop [-]: a few ulps.
constexpr double kGaussSeidelTolerance = 1e-14;
/// Margin of the swept test and of the contact candidates, in multiples of the largest travel
/// allowed per sub-step [-]: two sub-steps of travel, so a probe further away cannot touch
/// within the next sub-step.
constexpr double kMarginInSteps = 2.0;
/// Bisection steps of the restitution relations [-] (not in the step path; 200 halvings resolve
/// the bracket below round-off).
constexpr int kBisectionSteps = 200;

Mat3 Skew(const Vec3& v) noexcept {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

Mat3 RotationOf(const Vec3& phi) noexcept {
  const double angle = phi.norm();
  if (!(angle > 0.0)) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

/// The normal law of one contact in one sub-step: the impulse as a function of the midpoint
/// approach rate s, with the discrete gradient of U = k d_+^2 / 2 (see the header).
struct NormalStep {
  double k = 0.0;      // stiffness [N/m]
  double alpha = 0.0;  // Hunt-Crossley damping [s/m]
  double h = 0.0;      // sub-step [s]
  double d0 = 0.0;     // penetration at the start [m]

  /// Impulse [N s] for approach rate s [m/s]; `slope` its derivative in s.
  double Impulse(double s, double& slope) const noexcept {
    const double d1 = d0 + h * s;
    double spring = 0.0;  // (U(d1) - U(d0)) / (d1 - d0)
    double dspring = 0.0;
    double mean = 0.0;  // (d0_+ + d1_+) / 2
    double dmean = 0.0;
    if (d0 > 0.0 && d1 > 0.0) {
      spring = 0.5 * k * (d0 + d1);
      dspring = 0.5 * k * h;
      mean = 0.5 * (d0 + d1);
      dmean = 0.5 * h;
    } else if (d1 > 0.0) {  // touches within the step: d1 - d0 >= d1 > 0
      const double hs = d1 - d0;
      spring = 0.5 * k * d1 * d1 / hs;
      dspring = 0.5 * k * h * d1 * (d1 - 2.0 * d0) / (hs * hs);
      mean = 0.5 * d1;
      dmean = 0.5 * h;
    } else if (d0 > 0.0) {  // separates within the step: d1 - d0 <= -d0 < 0
      const double hs = d1 - d0;
      spring = -0.5 * k * d0 * d0 / hs;
      dspring = 0.5 * k * d0 * d0 * h / (hs * hs);
      mean = 0.5 * d0;
    }
    const double value = h * (spring + k * alpha * mean * s);
    if (!(value > 0.0)) {
      slope = 0.0;
      return 0.0;
    }
    slope = h * (dspring + k * alpha * (dmean * s + mean));
    return value;
  }
};

/// Solves p = Impulse(s0 - w p / 2) for the normal impulse p >= 0 (monotone: unique), by a
/// safeguarded Newton iteration from `guess` (the previous sweep's impulse: later sweeps change
/// it little, so it converges in a step or two).
double SolveNormalImpulse(const NormalStep& law, double s0, double w, double guess) noexcept {
  double slope = 0.0;
  const double hi0 = law.Impulse(s0, slope);
  if (!(hi0 > 0.0)) return 0.0;
  if (!(w > 0.0)) return hi0;  // both sides kinematic: the rate does not respond
  double lo = 0.0;
  double hi = hi0;
  double p = guess > 0.0 && guess < hi0 ? guess : 0.0;
  for (int i = 0; i < kNormalIterations; ++i) {
    const double f = p - law.Impulse(s0 - 0.5 * w * p, slope);
    if (f < 0.0) {
      lo = p;
    } else {
      hi = p;
    }
    const double df = 1.0 + 0.5 * w * slope;
    double next = p - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - p) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(p, next)) {
      return next;
    }
    p = next;
  }
  return p;
}

/// The bodies of the local model during the frame.
struct Bodies {
  BasketMotion basket;
  std::array<ProbeMotion, kMaxDockingProbes> probes{};
  int count = 0;
};

/// Exact motion at constant accelerations over `tau` [s] (rotations at the mean rate).
void AdvanceFree(Bodies& b, double tau) noexcept {
  BasketMotion& k = b.basket;
  k.p_AD += tau * k.v_AD + 0.5 * tau * tau * k.a_free_AD;
  k.v_AD += tau * k.a_free_AD;
  k.R_AD = RotationOf(tau * (k.w_AD_A + 0.5 * tau * k.dw_free_A)) * k.R_AD;
  k.w_AD_A += tau * k.dw_free_A;
  for (int i = 0; i < b.count; ++i) {
    ProbeMotion& p = b.probes[static_cast<std::size_t>(i)];
    p.p_AP += tau * p.v_AP + 0.5 * tau * tau * p.a_AP;
    p.v_AP += tau * p.a_AP;
    p.axis_A = (RotationOf(tau * p.w_AP_A) * p.axis_A).normalized();
  }
}

/// A probe's tip centre and shaft rear in D.
struct ProbeInD {
  Vec3 c_D;
  Vec3 axis_D;
  Vec3 rear_D;
};

ProbeInD ProbePose(const BasketMotion& k, const ProbeMotion& p, const ProbeGeometry& g) noexcept {
  ProbeInD out;
  out.c_D = k.R_AD.transpose() * (p.p_AP - k.p_AD);
  out.axis_D = k.R_AD.transpose() * p.axis_A;
  out.rear_D = out.c_D - g.shaft_length * out.axis_D;
  return out;
}

/// Speed bound of any probe point relative to the basket frame, and of its acceleration.
struct RelativeRates {
  double speed = 0.0;         // [m/s]
  double acceleration = 0.0;  // [m/s^2]
};

RelativeRates ProbeRates(const BasketMotion& k, const ProbeMotion& p,
                         const ProbeGeometry& g) noexcept {
  const Vec3 r = p.p_AP - k.p_AD;
  const Vec3 v_rel = p.v_AP - k.v_AD - k.w_AD_A.cross(r);
  const double w_rel = (p.w_AP_A - k.w_AD_A).norm();
  const double reach = r.norm() + g.shaft_length;
  RelativeRates out;
  out.speed = v_rel.norm() + w_rel * g.shaft_length;
  out.acceleration = (p.a_AP - k.a_free_AD).norm() +
                     (k.dw_free_A.norm() + k.w_AD_A.squaredNorm()) * reach +
                     2.0 * k.w_AD_A.norm() * v_rel.norm();
  return out;
}

/// Swept test of probe i over the next `tau` seconds of free motion: the time of the first
/// possible touch (tau when none).
double SweepProbeFree(const DockingContactParams& params, const Bodies& b, int i, double tau,
                      double margin) noexcept {
  const ProbeMotion& p = b.probes[static_cast<std::size_t>(i)];
  const ProbeGeometry& g = params.probe_types[static_cast<std::size_t>(p.type)];
  const ProbeInD start = ProbePose(b.basket, p, g);
  Bodies end = b;
  end.count = 0;  // only the basket and this probe move
  AdvanceFree(end, tau);
  ProbeMotion q = p;
  q.p_AP += tau * p.v_AP + 0.5 * tau * tau * p.a_AP;
  q.axis_A = (RotationOf(tau * p.w_AP_A) * p.axis_A).normalized();
  const ProbeInD stop = ProbePose(end.basket, q, g);
  // the true relative path bends away from the straight one by at most a_rel tau^2 / 8
  const double bend = 0.125 * ProbeRates(b.basket, p, g).acceleration * tau * tau;
  const SweptProbeResult hit =
      SweptProbe(params.basket, g, start.c_D, start.rear_D, stop.c_D, stop.rear_D, margin + bend);
  return hit.hit ? hit.fraction * tau : tau;
}

/// Distance of point `p` from the segment a -> b [m].
double SegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) noexcept {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// Smallest distance from the basket axis (x_D) of the segment a -> b in D [m].
double SegmentAxisDistance(const Vec3& a_D, const Vec3& b_D) noexcept {
  const Eigen::Vector2d a(a_D.y(), a_D.z());
  const Eigen::Vector2d ab(b_D.y() - a_D.y(), b_D.z() - a_D.z());
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp(-a.dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab).norm();
}

/// Round-off allowance of the bounds of ClearOfBasket [m]: far above the rounding of positions
/// of tens of metres, far below every length of the geometry.
constexpr double kBoundRoundOff = 1e-9;

/// Whether no active probe of `start` can touch the basket within the frame of free motion to
/// `end` (start advanced by AdvanceFree over the frame), by bounds alone: then the frame's
/// contact search finds no candidate within `margin` and each probe's swept test ends in its
/// first advancement step, so the frame is its free motion. The bounds: every surface a probe
/// can touch but the seat's forward bore (canopy, rim tube, and the throat a tip centre can
/// reach, x up to r_p) lies in the cylinder x in [x_r - r_r, r_p], rho <= R + r_r, and so in its
/// circumscribed sphere (centre x_s on the axis, radius R_s); a surface gap is a distance less
/// the probe's radius (r_p >= r_s), 1-Lipschitz in the position, and the swept test moves every
/// probe point by at most `rate` = max(|c_1 - c_0|, |rear_1 - rear_0|) along the frame; so with
/// d_0 the distance of the sphere's centre from the probe's segment at the start, the clearance
/// along the whole frame is at least d_0 - rate - R_s - r_p, and the condition is
///   d_0 - R_s - r_p - (margin + bend) - rate > kBoundRoundOff,
/// bend the swept test's allowance for the curved relative path. The seat's bore x >= -d_t,
/// rho <= r_t (a gap from any distance) is excluded for the tip centre's straight path, by x or
/// by rho. A probe whose canopy side is held (it neared the canopy) is never cleared here.
bool ClearOfBasket(const DockingContactParams& params, const DockingContactState& state,
                   const Bodies& start, const Bodies& end, double dt, double margin) noexcept {
  const BasketGeometry& g = params.basket;
  for (int i = 0; i < start.count; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const ProbeMotion& p = start.probes[ii];
    if (!p.active) continue;
    if (state.canopy_side[ii] != 0) return false;
    const ProbeGeometry& pg = params.probe_types[static_cast<std::size_t>(p.type)];
    const ProbeInD p0 = ProbePose(start.basket, p, pg);
    const ProbeInD p1 = ProbePose(end.basket, end.probes[ii], pg);
    const double bend = 0.125 * ProbeRates(start.basket, p, pg).acceleration * dt * dt;
    const double rate = std::max((p1.c_D - p0.c_D).norm(), (p1.rear_D - p0.rear_D).norm());
    const double reach = margin + bend + kBoundRoundOff;
    const double x_lo = g.rim_x() - g.rim_tube_radius;
    const double x_hi = pg.tip_radius;
    const double rho = std::max(g.rim_radius + g.rim_tube_radius, g.throat_radius + pg.tip_radius);
    const Vec3 centre(0.5 * (x_lo + x_hi), 0.0, 0.0);
    const double radius = std::hypot(0.5 * (x_hi - x_lo), rho);
    const double d0 = SegmentDistance(centre, p0.c_D, p0.rear_D);
    if (!(d0 - radius - pg.tip_radius - reach - rate > 0.0)) return false;
    const bool aft_of_bore = std::max(p0.c_D.x(), p1.c_D.x()) < -g.throat_depth - reach;
    if (!aft_of_bore && !(SegmentAxisDistance(p0.c_D, p1.c_D) > g.throat_radius + reach)) {
      return false;
    }
  }
  return true;
}

double StiffnessOf(const DockingContactParams& params, BasketFeature f) noexcept {
  switch (f) {
    case BasketFeature::kRim:
      return params.rim_stiffness;
    case BasketFeature::kCanopy:
      return params.canopy_stiffness;
    case BasketFeature::kThroat:
    case BasketFeature::kSeat:
      return params.coupling_stiffness;
    case BasketFeature::kNone:
      break;
  }
  return 0.0;
}

/// The candidate contacts (gap <= margin) at the current pose; updates the canopy sides.
/// `skip_seat` leaves out the seat of that probe (it latches in this sub-step).
void CollectContacts(const DockingContactParams& params, DockingContactState& state,
                     const Bodies& b, double margin, int skip_seat,
                     DockingContactWorkspace& ws) noexcept {
  ws.contact_count = 0;
  const BasketMotion& k = b.basket;
  for (int i = 0; i < b.count; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const ProbeMotion& p = b.probes[ii];
    if (!p.active) continue;
    const ProbeGeometry& g = params.probe_types[static_cast<std::size_t>(p.type)];
    const ProbeInD pose = ProbePose(k, p, g);
    const TipShellCandidates shell =
        TipShellProximity(params.basket, g.tip_radius, pose.c_D, state.canopy_side[ii]);
    // the canopy side is held while the tip is near it, free again once it is clear
    state.canopy_side[ii] =
        shell.canopy.gap <= margin ? static_cast<std::int8_t>(shell.canopy.canopy_side) : 0;
    // the shell surface: by largest stored energy k d^2 / 2 (continuous across a change of
    // surface), or by smallest gap while none penetrates
    const FeatureProximity* best = nullptr;
    double best_energy = 0.0;
    for (const FeatureProximity* f : {&shell.canopy, &shell.throat, &shell.seat}) {
      if (f->feature == BasketFeature::kNone || !(f->gap <= margin)) continue;
      if (i == skip_seat && f->feature == BasketFeature::kSeat) continue;
      const double depth = std::max(0.0, -f->gap);
      const double energy = StiffnessOf(params, f->feature) * depth * depth;
      if (best == nullptr || energy > best_energy ||
          (energy == best_energy && f->gap < best->gap)) {
        best = f;
        best_energy = energy;
      }
    }
    const FeatureProximity rim = ProbeRimProximity(params.basket, g, pose.c_D, pose.axis_D);
    for (const FeatureProximity* f : {best, &rim}) {
      if (f == nullptr || !(f->gap <= margin)) continue;
      ContactPoint& c = ws.contacts[static_cast<std::size_t>(ws.contact_count++)];
      c.probe = i;
      c.feature = f->feature;
      c.part = f->part;
      c.stiffness = StiffnessOf(params, f->feature);
      c.depth = -f->gap;
      c.normal_A = k.R_AD * f->normal_D;
      c.r_A = k.R_AD * f->point_D;
      const Vec3 q_A = k.p_AD + k.R_AD * f->probe_point_D;
      const Vec3 v_probe = p.v_AP + p.w_AP_A.cross(q_A - p.p_AP);
      c.u_A = v_probe - (k.v_AD + k.w_AD_A.cross(c.r_A));
      c.impulse_A.setZero();
      c.normal_impulse = 0.0;
      c.approach_rate = 0.0;
    }
  }
}

/// The dynamic data of the contacts for a sub-step of h.
void PrepareContacts(const Bodies& b, double h, DockingContactWorkspace& ws) noexcept {
  const BasketMotion& k = b.basket;
  for (int c = 0; c < ws.contact_count; ++c) {
    ContactPoint& cp = ws.contacts[static_cast<std::size_t>(c)];
    const ProbeMotion& p = b.probes[static_cast<std::size_t>(cp.probe)];
    // the change of the two points' velocities the free motion causes, with the contact point
    // held for the sub-step (it is found again at the next one), so that the velocity changes
    // here are exactly those the bodies take and the work identity holds
    cp.du_free_A = h * (p.a_AP - k.a_free_AD - k.dw_free_A.cross(cp.r_A));
    Eigen::Matrix<double, 6, 3> jt;
    jt.topRows<3>().setIdentity();
    jt.bottomRows<3>() = Skew(cp.r_A);
    cp.g_jt = k.mobility * jt;
    cp.w_self = p.inverse_mass * Mat3::Identity() + cp.g_jt.topRows<3>() -
                Skew(cp.r_A) * cp.g_jt.bottomRows<3>();
  }
}

/// Block (c, d) of the Delassus matrix: the change of contact c's relative velocity per unit
/// impulse at contact d.
Mat3 Coupling(const Bodies& b, const ContactPoint& c, const ContactPoint& d) noexcept {
  Mat3 w = d.g_jt.topRows<3>() - Skew(c.r_A) * d.g_jt.bottomRows<3>();
  if (c.probe == d.probe) {
    w += b.probes[static_cast<std::size_t>(c.probe)].inverse_mass * Mat3::Identity();
  }
  return w;
}

/// The midpoint relative velocity of contact c for the current impulses.
Vec3 MidpointVelocity(const Bodies& b, const DockingContactWorkspace& ws, int c) noexcept {
  const ContactPoint& cp = ws.contacts[static_cast<std::size_t>(c)];
  Vec3 u = cp.u_A + 0.5 * cp.du_free_A;
  for (int d = 0; d < ws.contact_count; ++d) {
    const ContactPoint& dp = ws.contacts[static_cast<std::size_t>(d)];
    u += 0.5 * (d == c ? cp.w_self : Coupling(b, cp, dp)) * dp.impulse_A;
  }
  return u;
}

/// Solves the contact impulses of a sub-step by Gauss-Seidel sweeps; returns the sweeps taken.
int SolveImpulses(const DockingContactParams& params, const Bodies& b, double h,
                  DockingContactWorkspace& ws) noexcept {
  int sweeps = 0;
  for (int sweep = 0; sweep < kGaussSeidelSweeps; ++sweep) {
    sweeps = sweep + 1;
    double change = 0.0;
    double size = 0.0;
    for (int c = 0; c < ws.contact_count; ++c) {
      ContactPoint& cp = ws.contacts[static_cast<std::size_t>(c)];
      const Vec3 old = cp.impulse_A;
      // everything but this contact's own impulse
      const Vec3 base = MidpointVelocity(b, ws, c) - 0.5 * cp.w_self * cp.impulse_A;
      const Vec3& n = cp.normal_A;
      const Mat3& w = cp.w_self;
      const Vec3 friction_old = old - n.dot(old) * n;
      // normal: the discrete-gradient law at the midpoint approach rate. Sliding (at the last
      // sweep's normal impulse), the friction is -mu p_n t along the slip direction t and moves
      // the normal rate by -mu (n . W t) p_n / 2: folded into the normal equation, the sweeps
      // are left only t's weak dependence on p_n to converge (with the last sweep's friction
      // held, their contraction was ~0.1 per sweep)
      const double w_n = n.dot(w * n);
      const NormalStep law{cp.stiffness, params.damping, h, cp.depth};
      double s0 = -n.dot(base + 0.5 * w * friction_old);
      double w_normal = w_n;
      if (cp.normal_impulse > 0.0) {
        const Vec3 v_last = base + 0.5 * w * (cp.normal_impulse * n);
        const Vec3 slip_last = v_last - n.dot(v_last) * n;
        const double slip_speed_last = slip_last.norm();
        const double limit_last = params.friction_coefficient * cp.normal_impulse;
        if (slip_speed_last > 0.0 && limit_last > 0.0) {
          const Vec3 t = slip_last / slip_speed_last;
          const double w_t = std::max(0.0, t.dot(w * t));
          const double w_folded = w_n - params.friction_coefficient * n.dot(w * t);
          if (slip_speed_last - 0.5 * w_t * limit_last >= params.friction_speed && w_folded > 0.0) {
            s0 = -n.dot(base);
            w_normal = w_folded;
          }
        }
      }
      const double p_n = SolveNormalImpulse(law, s0, w_normal, cp.normal_impulse);
      // friction: regularised Coulomb against the midpoint slip, never reversing it
      Vec3 p_t = Vec3::Zero();
      const Vec3 v = base + 0.5 * w * (p_n * n);
      const Vec3 slip = v - n.dot(v) * n;
      const double slip_speed = slip.norm();
      const double limit = params.friction_coefficient * p_n;
      if (slip_speed > 0.0 && limit > 0.0) {
        const Vec3 t = slip / slip_speed;
        const double w_t = std::max(0.0, t.dot(w * t));
        double p = limit;
        if (slip_speed - 0.5 * w_t * limit < params.friction_speed) {
          p = limit * slip_speed / (params.friction_speed + 0.5 * limit * w_t);
        }
        p_t = -p * t;
      }
      cp.impulse_A = p_n * n + p_t;
      cp.normal_impulse = p_n;
      change = std::max(change, (cp.impulse_A - old).norm());
      size = std::max(size, cp.impulse_A.norm());
    }
    if (change <= kGaussSeidelTolerance * size || ws.contact_count == 0) break;
  }
  return sweeps;
}

/// The probes with a valid type and finite motion stay active; the others take no part.
void KeepValidProbes(const DockingContactParams& params, Bodies& b) noexcept {
  for (int i = 0; i < b.count; ++i) {
    ProbeMotion& p = b.probes[static_cast<std::size_t>(i)];
    const bool valid = p.type >= 0 && p.type < params.probe_type_count && p.p_AP.allFinite() &&
                       p.v_AP.allFinite() && p.axis_A.allFinite() && p.w_AP_A.allFinite();
    p.active = p.active && valid;
  }
}

bool Finite(const BasketMotion& k) noexcept {
  return k.p_AD.allFinite() && k.R_AD.allFinite() && k.v_AD.allFinite() && k.w_AD_A.allFinite() &&
         k.a_free_AD.allFinite() && k.dw_free_A.allFinite() && k.mobility.allFinite();
}

bool Finite(const ProbeMotion& p) noexcept {
  return p.p_AP.allFinite() && p.v_AP.allFinite() && p.a_AP.allFinite() && p.axis_A.allFinite() &&
         p.w_AP_A.allFinite() && std::isfinite(p.inverse_mass);
}

}  // namespace

const char* CheckDockingContactParams(const DockingContactParams& p) noexcept {
  if (!(p.probe_type_count >= 1 && p.probe_type_count <= kMaxProbeTypes)) {
    return "probe type count must be in [1, 8]";
  }
  for (int i = 0; i < p.probe_type_count; ++i) {
    const ProbeGeometry& g = p.probe_types[static_cast<std::size_t>(i)];
    if (const char* why = CheckProbeGeometry(g); why[0] != '\0') return why;
    if (const char* why = CheckBasketGeometry(p.basket, g.tip_radius); why[0] != '\0') return why;
  }
  for (const double k : {p.rim_stiffness, p.canopy_stiffness, p.coupling_stiffness}) {
    if (!(k > 0.0 && std::isfinite(k))) return "contact stiffness must be > 0 N/m";
  }
  if (!(p.damping >= 0.0 && std::isfinite(p.damping))) return "contact damping must be >= 0 s/m";
  if (!(p.friction_coefficient >= 0.0 && std::isfinite(p.friction_coefficient))) {
    return "friction coefficient must be >= 0";
  }
  if (!(p.friction_speed > 0.0 && std::isfinite(p.friction_speed))) {
    return "friction regularisation speed must be > 0 m/s";
  }
  if (!(p.substep_phase > 0.0 && p.substep_phase <= 1.0)) {
    return "sub-step phase must be in (0, 1] rad";
  }
  if (!(p.substep_travel > 0.0 && p.substep_travel <= 1.0)) {
    return "sub-step travel must be in (0, 1]";
  }
  if (!(p.max_substeps >= 1 && p.max_substeps <= kMaxContactSubsteps)) {
    return "max sub-steps must be in [1, 1024]";
  }
  return "";
}

double HuntCrossleyRestitution(double alpha, double speed) noexcept {
  const double z0 = alpha * speed;
  if (!(z0 > 0.0)) return 1.0;
  // G(v) = alpha v - ln(1 + alpha v) is the same at impact (v0) and rebound (-v_r)
  const double g0 = z0 - std::log1p(z0);
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double z = 0.5 * (lo + hi);
    if (-z - std::log1p(-z) < g0) {
      lo = z;
    } else {
      hi = z;
    }
  }
  return 0.5 * (lo + hi) / z0;
}

double HuntCrossleyDamping(double restitution, double speed) noexcept {
  const double e = restitution;
  if (!(e > 0.0 && e < 1.0 && speed > 0.0)) return 0.0;
  // f(z) = G(z) - G(-e z), z = alpha v: positive below the root, -inf at z = 1/e
  auto f = [e](double z) { return z * (1.0 + e) - std::log1p(z) + std::log1p(-e * z); };
  double lo = 0.0;
  double hi = 1.0 / e;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double z = 0.5 * (lo + hi);
    if (f(z) > 0.0) {
      lo = z;
    } else {
      hi = z;
    }
  }
  return 0.5 * (lo + hi) / speed;
}

BasketMobility RigidBasketMobility(double mass, const Vec3& cg_A,
                                   const Mat3& inertia_cg_A) noexcept {
  // kinetic energy of the body at x_0: v_cg = v_0 + w x d
  BasketMobility m;
  const Mat3 d = Skew(cg_A);
  m.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass * d;
  m.bottomLeftCorner<3, 3>() = mass * d;
  m.bottomRightCorner<3, 3>() = inertia_cg_A + mass * d.transpose() * d;
  return m.ldlt().solve(BasketMobility::Identity());
}

ContactForces ContactForcesAt(const DockingContactParams& params, const DockingContactState& state,
                              const BasketMotion& basket, int probe_count,
                              const std::array<ProbeMotion, kMaxDockingProbes>& probes) noexcept {
  ContactForces out;
  out.on_probe_A.fill(Vec3::Zero());
  DockingContactState sides = state;  // the sides are read, not changed
  Bodies b{basket, probes, std::clamp(probe_count, 0, kMaxDockingProbes)};
  KeepValidProbes(params, b);
  DockingContactWorkspace ws;
  CollectContacts(params, sides, b, 0.0, -1, ws);
  for (int c = 0; c < ws.contact_count; ++c) {
    const ContactPoint& cp = ws.contacts[static_cast<std::size_t>(c)];
    if (!(cp.depth > 0.0)) continue;
    const Vec3& n = cp.normal_A;
    const double rate = -n.dot(cp.u_A);  // approach rate
    const double f_n = std::max(0.0, cp.stiffness * cp.depth * (1.0 + params.damping * rate));
    const Vec3 slip = cp.u_A - n.dot(cp.u_A) * n;
    const double slip_speed = slip.norm();
    Vec3 f = f_n * n;
    if (slip_speed > 0.0) {
      const double f_t =
          params.friction_coefficient * f_n * std::min(1.0, slip_speed / params.friction_speed);
      f -= f_t * slip / slip_speed;
    }
    out.on_probe_A[static_cast<std::size_t>(cp.probe)] += f;
    out.force_A -= f;
    out.moment_A -= cp.r_A.cross(f);
    out.power_W += f.dot(cp.u_A);
    ++out.contacts;
  }
  const double f2 = out.force_A.squaredNorm();
  if (f2 > 0.0) out.point_A = out.force_A.cross(out.moment_A) / f2;
  return out;
}

void UpdateCanopySides(const DockingContactParams& params, DockingContactState& state,
                       const BasketMotion& basket, int probe_count,
                       const std::array<ProbeMotion, kMaxDockingProbes>& probes) noexcept {
  Bodies b{basket, probes, std::clamp(probe_count, 0, kMaxDockingProbes)};
  KeepValidProbes(params, b);
  DockingContactWorkspace ws;
  double thinnest = params.basket.rim_tube_radius;
  for (int i = 0; i < b.count; ++i) {
    const ProbeMotion& p = b.probes[static_cast<std::size_t>(i)];
    if (!p.active) continue;
    const ProbeGeometry& g = params.probe_types[static_cast<std::size_t>(p.type)];
    thinnest = std::min({thinnest, g.tip_radius, g.shaft_radius});
  }
  CollectContacts(params, state, b, kMarginInSteps * params.substep_travel * thinnest, -1, ws);
}

const char* DockingContactStatusName(DockingContactStatus status) noexcept {
  switch (status) {
    case DockingContactStatus::kOk:
      return "ok";
    case DockingContactStatus::kSubstepLimit:
      return "substep_limit";
    case DockingContactStatus::kNonFinite:
      return "non_finite";
    case DockingContactStatus::kBadInput:
      return "bad_input";
  }
  return "ok";
}

DockingContactStatus StepDockingContact(const DockingContactParams& params,
                                        DockingContactState& state, DockingContactWorkspace& ws,
                                        const DockingContactInputs& in, double dt,
                                        DockingContactResult& out) noexcept {
  out = DockingContactResult{};
  out.basket_end = in.basket;
  out.probes_end = in.probes;
  // inputs
  bool good = std::isfinite(dt) && dt > 0.0 && in.probe_count >= 0 &&
              in.probe_count <= kMaxDockingProbes && Finite(in.basket) &&
              std::isfinite(in.capture_min_closure_speed);
  for (int i = 0; good && i < in.probe_count; ++i) {
    const ProbeMotion& p = in.probes[static_cast<std::size_t>(i)];
    good = Finite(p) && p.type >= 0 && p.type < params.probe_type_count && p.inverse_mass >= 0.0 &&
           std::abs(p.axis_A.norm() - 1.0) < 1e-6;
  }
  if (!good) {
    out.status = DockingContactStatus::kBadInput;
    return out.status;
  }

  Bodies b{in.basket, in.probes, in.probe_count};
  // the travel allowed per sub-step: a fraction of the thinnest shape
  double thinnest = params.basket.rim_tube_radius;
  for (int i = 0; i < b.count; ++i) {
    const ProbeMotion& p = b.probes[static_cast<std::size_t>(i)];
    if (!p.active) continue;
    const ProbeGeometry& g = params.probe_types[static_cast<std::size_t>(p.type)];
    thinnest = std::min({thinnest, g.tip_radius, g.shaft_radius});
  }
  const double travel = params.substep_travel * thinnest;
  const double margin = kMarginInSteps * travel;
  const double r_capture = params.basket.capture_radius;

  // a frame in which no probe can reach the basket (ClearOfBasket): its free motion, as the
  // loop below finds it after a contact search and a swept test per probe
  {
    Bodies free_end = b;
    AdvanceFree(free_end, dt);
    if (ClearOfBasket(params, state, b, free_end, dt, margin)) {
      out.end_time_s = dt;
      out.basket_end = free_end.basket;
      out.probes_end = free_end.probes;
      out.status = DockingContactStatus::kOk;
      return out.status;
    }
  }

  double t = 0.0;
  bool limited = false;
  ContactLoads& loads = out.loads;
  while (t < dt) {
    const double remaining = dt - t;
    // travel bound of every active probe (a probe far away must not jump a surface either)
    double speed = 0.0;
    for (int i = 0; i < b.count; ++i) {
      const ProbeMotion& p = b.probes[static_cast<std::size_t>(i)];
      if (!p.active) continue;
      const ProbeGeometry& g = params.probe_types[static_cast<std::size_t>(p.type)];
      const RelativeRates r = ProbeRates(b.basket, p, g);
      speed = std::max(speed, r.speed + r.acceleration * remaining);
    }
    CollectContacts(params, state, b, margin, -1, ws);
    if (ws.contact_count == 0) {
      // free flight: sweep every probe to its first possible touch
      double tau = remaining;
      for (int i = 0; i < b.count; ++i) {
        if (!b.probes[static_cast<std::size_t>(i)].active) continue;
        tau = std::min(tau, SweepProbeFree(params, b, i, tau, margin));
        ++out.sweeps;
      }
      const double step = speed > 0.0 ? travel / speed : remaining;
      if (tau >= remaining) {
        AdvanceFree(b, remaining);
        t = dt;
        break;
      }
      if (tau > step) {
        AdvanceFree(b, tau);
        t += tau;
        continue;
      }
      // within one sub-step of a surface: sub-step towards it (no contact yet)
    }

    // sub-step: accuracy of each contact's oscillation, travel, and the sub-step budget
    double h = remaining;
    if (speed > 0.0) h = std::min(h, travel / speed);
    PrepareContacts(b, 1.0, ws);  // the inverse masses do not depend on h
    for (int c = 0; c < ws.contact_count; ++c) {
      const ContactPoint& cp = ws.contacts[static_cast<std::size_t>(c)];
      const double w_n = cp.normal_A.dot(cp.w_self * cp.normal_A);
      const double omega = std::sqrt(std::max(0.0, cp.stiffness * w_n));
      if (omega > 0.0) h = std::min(h, params.substep_phase / omega);
    }
    const int left = params.max_substeps - out.substeps;
    if (left <= 1) {
      limited = limited || h < remaining;
      h = remaining;
    } else if (h < remaining / left) {
      limited = true;
      h = remaining / left;
    }

    // a latch-plane crossing within the sub-step (free prediction): report, and a capture
    // ends the frame at the crossing
    int capture = -1;
    double capture_fraction = 1.0;
    bool in_throat = false;  // only a tip in the throat can reach the latch plane
    for (int i = 0; i < b.count && !in_throat; ++i) {
      const ProbeMotion& p = b.probes[static_cast<std::size_t>(i)];
      if (!p.active) continue;
      const ProbeGeometry& g = params.probe_types[static_cast<std::size_t>(p.type)];
      const Vec3 c0 = ProbePose(b.basket, p, g).c_D;
      in_throat = c0.x() < 0.0 && c0.x() > -(params.basket.throat_depth + g.tip_radius) &&
                  c0.tail<2>().norm() <= params.basket.throat_radius;
    }
    if (in_throat) {
      Bodies next = b;
      AdvanceFree(next, h);
      for (int i = 0; i < b.count; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        const ProbeMotion& p = b.probes[ii];
        if (!p.active) continue;
        const ProbeGeometry& g = params.probe_types[static_cast<std::size_t>(p.type)];
        const Vec3 c0 = ProbePose(b.basket, p, g).c_D;
        const Vec3 c1 = ProbePose(next.basket, next.probes[ii], g).c_D;
        if (!(c0.x() < 0.0 && c1.x() >= 0.0)) continue;
        const double f = c0.x() / (c0.x() - c1.x());
        const Vec3 cf = c0 + f * (c1 - c0);
        const double offset = cf.tail<2>().norm();
        if (offset > params.basket.throat_radius) continue;  // not inside the coupling
        ProbeContactReport& rep = out.probes[ii];
        const double closure = (c1.x() - c0.x()) / h;
        if (!rep.crossed_latch_plane) {
          rep.crossed_latch_plane = true;
          rep.crossing_time_s = t + f * h;
          rep.crossing_offset_m = offset;
          rep.crossing_closure_speed_mps = closure;
        }
        if (p.capture_armed && offset <= r_capture && closure >= in.capture_min_closure_speed &&
            (capture < 0 || f < capture_fraction)) {
          capture = i;
          capture_fraction = f;
          rep.crossing_time_s = t + f * h;
          rep.crossing_offset_m = offset;
          rep.crossing_closure_speed_mps = closure;
        }
      }
    }
    if (capture >= 0) {
      h *= capture_fraction;
      CollectContacts(params, state, b, margin, capture, ws);
    }

    // impulses
    PrepareContacts(b, h, ws);
    SolveImpulses(params, b, h, ws);

    // apply them: velocities, then positions by the mean velocity (the midpoint rule)
    Vec3 basket_impulse = Vec3::Zero();
    Vec3 basket_moment = Vec3::Zero();
    std::array<Vec3, kMaxDockingProbes> probe_impulse;
    probe_impulse.fill(Vec3::Zero());
    Eigen::Matrix<double, 6, 1> basket_change = Eigen::Matrix<double, 6, 1>::Zero();
    for (int c = 0; c < ws.contact_count; ++c) {
      ContactPoint& cp = ws.contacts[static_cast<std::size_t>(c)];
      const Vec3 u_mid = MidpointVelocity(b, ws, c);
      cp.approach_rate = -cp.normal_A.dot(u_mid);
      loads.work_J += cp.impulse_A.dot(u_mid);
      probe_impulse[static_cast<std::size_t>(cp.probe)] += cp.impulse_A;
      basket_impulse -= cp.impulse_A;
      basket_moment -= cp.r_A.cross(cp.impulse_A);
      basket_change -= cp.g_jt * cp.impulse_A;
      const double force = cp.impulse_A.norm() / h;
      loads.peak_force_N = std::max(loads.peak_force_N, force);
      ProbeContactReport& rep = out.probes[static_cast<std::size_t>(cp.probe)];
      rep.peak_force_N = std::max(rep.peak_force_N, force);
      rep.impulse_A -= cp.impulse_A;
      if (!rep.touched && cp.normal_impulse > 0.0) {
        rep.touched = true;
        rep.first_feature = cp.feature;
        rep.first_part = cp.part;
        const double onset = cp.depth < 0.0 && cp.approach_rate > 0.0
                                 ? std::clamp(-cp.depth / (h * cp.approach_rate), 0.0, 1.0)
                                 : 0.0;
        rep.first_time_s = t + onset * h;
        rep.first_closure_speed_mps = cp.approach_rate;
        rep.first_point_A = b.basket.p_AD + cp.r_A;
      }
    }
    BasketMotion& k = b.basket;
    const Vec3 v0 = k.v_AD;
    const Vec3 w0 = k.w_AD_A;
    k.v_AD += h * k.a_free_AD + basket_change.head<3>();
    k.w_AD_A += h * k.dw_free_A + basket_change.tail<3>();
    k.p_AD += 0.5 * h * (v0 + k.v_AD);
    k.R_AD = RotationOf(0.5 * h * (w0 + k.w_AD_A)) * k.R_AD;
    for (int i = 0; i < b.count; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      ProbeMotion& p = b.probes[ii];
      const Vec3 v_start = p.v_AP;
      p.v_AP += h * p.a_AP + p.inverse_mass * probe_impulse[ii];
      p.p_AP += 0.5 * h * (v_start + p.v_AP);
      p.axis_A = (RotationOf(h * p.w_AP_A) * p.axis_A).normalized();
    }
    const double t_mid = t + 0.5 * h;
    loads.impulse_A += basket_impulse;
    loads.angular_impulse_A += basket_moment;
    loads.impulse_moment_A += (dt - t_mid) * basket_impulse;
    loads.angular_impulse_moment_A += (dt - t_mid) * basket_moment;
    ++out.substeps;
    t += h;

    bool finite = Finite(b.basket);
    for (int i = 0; finite && i < b.count; ++i)
      finite = Finite(b.probes[static_cast<std::size_t>(i)]);
    if (!finite) {
      out.loads = ContactLoads{};
      out.status = DockingContactStatus::kNonFinite;
      return out.status;
    }
    if (capture >= 0) {
      out.captured_probe = capture;
      out.probes[static_cast<std::size_t>(capture)].captured = true;
      break;
    }
  }

  out.end_time_s = std::min(t, dt);
  out.basket_end = b.basket;
  out.probes_end = b.probes;
  loads.force_A = loads.impulse_A / dt;
  loads.moment_A = loads.angular_impulse_A / dt;
  const double f2 = loads.force_A.squaredNorm();
  if (f2 > 0.0) loads.point_A = loads.force_A.cross(loads.moment_A) / f2;
  out.status = limited ? DockingContactStatus::kSubstepLimit : DockingContactStatus::kOk;
  return out.status;
}

}  // namespace aar
