#pragma once
/// \file
/// The shapes of probe-and-drogue docking (DESIGN §4.11): the receiver's probe (nozzle head and
/// the last part of its shaft) and the basket (canopy cone, rim ring, coupling throat and the
/// latch seat), and the distance queries the contact model (core/drogue/docking_contact.hpp) is
/// built on, including the swept (continuous) test of a probe's path over one frame.
///
/// Basket frame D (core/common/frames.hpp): origin at the coupling point x_0, x_D forward along
/// the basket axis (from the canopy to the coupling, towards the tanker). The basket is a body of
/// revolution about x_D; with x the axial and \rho the radial coordinate of a point, every
/// surface is the revolution of a curve in the meridional half-plane (x, \rho \ge 0), and the
/// distance of a point from a surface of revolution is its distance in that half-plane:
///  - latch plane x = 0: the probe's tip centre sits there when latched (so the hose end, which is
///    x_0, follows the tip centre when coupled);
///  - coupling throat: the bore of radius r_t from the throat entrance x = -d_t to the seat;
///  - seat: the face x = r_p (r_p the nozzle head radius) that stops a tip whose centre reaches
///    the latch plane without latching;
///  - canopy: the cone (a thin shell) from the throat entrance (x = -d_t, \rho = r_t) towards the
///    rim circle (x_r = -d_t - d_c, \rho = R), ending where it meets the rim tube;
///  - rim: a torus, the circle (x_r, R) swept by a tube of radius r_r.
/// The probe: a sphere of radius r_p about the tip centre c (the nozzle head) and a capsule of
/// radius r_s \le r_p along the probe axis u from c back to c - l_s u (the last part of the
/// shaft). Tip against canopy, throat and seat; tip or shaft against the rim.
///
/// Swept test: conservative advancement (B. Mirtich, "Timewarp rigid body simulation", SIGGRAPH
/// 2000; J. Zhang et al., "Continuous collision detection for articulated models using Taylor
/// models and temporal culling", SIGGRAPH 2007): along a path on which every point of the probe
/// moves by at most L per unit of the path parameter, the clearance g (a distance, so
/// 1-Lipschitz in the positions) cannot reach zero before t + g(t)/L, so stepping by g/L never
/// steps over a contact, however thin the rim and however fast the tip.
///
/// Valid range: any pose (the canopy is two-sided, its side chosen by the caller while touching);
/// the outside of the coupling body ahead of the canopy (x > -d_t, \rho > r_t) is not a surface.
/// Algebraic, no time-step limit. Real-time safe (noexcept, no allocation).

#include <cstdint>

#include "core/common/frames.hpp"

namespace aar {

/// The receiver's refuelling probe, in the receiver body frame R.
struct ProbeGeometry {
  Vec3 tip_R = Vec3(5.6, -0.7, -0.9);  ///< tip centre (nozzle head centre) in R [m]
  Vec3 axis_R = Vec3::UnitX();         ///< unit forward axis of the probe's last part, in R [-]
  double tip_radius = 0.035;           ///< nozzle head radius r_p [m]
  double shaft_radius = 0.035;         ///< shaft radius r_s <= r_p [m]
  double shaft_length = 0.8;           ///< modelled last part of the shaft behind c, l_s [m]
};

/// The basket's surfaces in its frame D (see the file comment).
struct BasketGeometry {
  double rim_radius = 0.406;       ///< rim circle radius R (32-inch-class basket) [m]
  double rim_tube_radius = 0.025;  ///< rim tube radius r_r [m]
  double canopy_depth = 0.5;       ///< throat entrance to the rim plane along the axis, d_c [m]
  double throat_radius = 0.055;    ///< coupling bore radius r_t [m]
  double throat_depth = 0.12;      ///< throat entrance to the latch plane, d_t [m]
  double capture_radius = 0.015;   ///< largest tip-centre offset from the axis that latches [m]

  /// Axial position of the rim plane x_r = -(d_t + d_c) [m].
  [[nodiscard]] double rim_x() const noexcept { return -(throat_depth + canopy_depth); }
};

/// "" when `probe` is usable, otherwise one line naming the first bad value.
const char* CheckProbeGeometry(const ProbeGeometry& probe) noexcept;
/// "" when `basket` is usable with a nozzle head of `tip_radius` [m], otherwise one line naming
/// the first bad value.
const char* CheckBasketGeometry(const BasketGeometry& basket, double tip_radius) noexcept;

/// A surface of the basket.
enum class BasketFeature : std::uint8_t {
  kNone,    ///< no surface
  kRim,     ///< the rim torus
  kCanopy,  ///< the canopy cone
  kThroat,  ///< the coupling bore
  kSeat,    ///< the latch seat face
};

/// Name of a feature ("rim", "canopy", ...).
const char* BasketFeatureName(BasketFeature feature) noexcept;

/// Which part of the probe touches.
enum class ProbePart : std::uint8_t {
  kTip,    ///< the nozzle head sphere
  kShaft,  ///< the shaft capsule
};

/// The nearest approach of a probe shape to one basket surface, in D.
struct FeatureProximity {
  BasketFeature feature = BasketFeature::kNone;  ///< which surface (kNone: none in reach)
  ProbePart part = ProbePart::kTip;              ///< which probe shape
  double gap = 0.0;                   ///< surface distance; negative: penetration depth [m]
  Vec3 normal_D = Vec3::UnitX();      ///< unit normal of the basket surface towards the probe [-]
  Vec3 point_D = Vec3::Zero();        ///< closest point of the basket surface, from x_0 [m]
  Vec3 probe_point_D = Vec3::Zero();  ///< centre-line point of the probe shape nearest to it [m]
  int canopy_side = 0;                ///< canopy: +1 the probe is outside, -1 inside [-]
};

/// The tip's nearest approach to each shell surface; a surface out of reach has feature kNone.
struct TipShellCandidates {
  FeatureProximity canopy;  ///< the canopy cone
  FeatureProximity throat;  ///< the coupling bore (only from inside the throat)
  FeatureProximity seat;    ///< the latch seat face (only from inside the throat)
};

/// The tip sphere of radius `tip_radius` [m] about `c_D` [m] against the canopy, the throat bore
/// and the seat. `canopy_side` (+1 outside, -1 inside, 0 from the geometry) fixes the side of the
/// two-sided canopy a touching tip is pushed back to, so that a deep penetration never pushes it
/// through. Real-time safe.
TipShellCandidates TipShellProximity(const BasketGeometry& basket, double tip_radius,
                                     const Vec3& c_D, int canopy_side) noexcept;

/// The probe (tip sphere about `c_D` and shaft capsule along `axis_D` behind it) against the rim
/// torus: the nearer of the two shapes. Real-time safe.
FeatureProximity ProbeRimProximity(const BasketGeometry& basket, const ProbeGeometry& probe,
                                   const Vec3& c_D, const Vec3& axis_D) noexcept;

/// The smallest gap of the probe at tip centre `c_D` with axis `axis_D` to any basket surface
/// (canopy two-sided) [m]: the clearance of the swept test. Real-time safe.
double ProbeClearance(const BasketGeometry& basket, const ProbeGeometry& probe, const Vec3& c_D,
                      const Vec3& axis_D) noexcept;

/// Outcome of a swept test.
struct SweptProbeResult {
  bool hit = false;       ///< the clearance reaches `margin` on the path
  double fraction = 1.0;  ///< path parameter in [0, 1] where it first does (1 when no hit)
  int iterations = 0;     ///< advancement steps taken [-]
};

/// Largest number of conservative-advancement steps of SweptProbe().
inline constexpr int kMaxSweepIterations = 64;

/// Swept test of the probe along the straight path, in D, of its tip centre from `c0_D` to
/// `c1_D` and of its shaft's rear end from `rear0_D` to `rear1_D` (axis and shaft length follow
/// from the two): the first path parameter at which the clearance falls to `margin` [m]
/// (conservative advancement; after kMaxSweepIterations steps it reports a hit where it stands,
/// which is early, never late). Real-time safe.
SweptProbeResult SweptProbe(const BasketGeometry& basket, const ProbeGeometry& probe,
                            const Vec3& c0_D, const Vec3& rear0_D, const Vec3& c1_D,
                            const Vec3& rear1_D, double margin) noexcept;

}  // namespace aar
