#pragma once
/// \file
/// Propeller slipstream of the tanker (seed §2.2, the paper's four steps, Fig. 4-6; DESIGN §4.3).

#include <array>
#include <complex>
#include <span>

#include "core/common/frames.hpp"

namespace aar {

/// Largest number of propellers.
inline constexpr int kMaxPropellers = 8;

/// Sense of rotation of a propeller, seen from behind (looking forward).
enum class RotationSense { kClockwise, kCounterClockwise };

/// What one propeller's slipstream is built from (tanker.propellers[i] of the configuration).
struct PropellerSpec {
  Vec3 p_T_hub = Vec3::Zero();                         ///< hub in T, from the reference point [m]
  double diameter = 4.11;                              ///< disk diameter [m]
  double hub_radius = 0.5;                             ///< spinner radius [m]
  RotationSense rotation = RotationSense::kClockwise;  ///< seen from behind
  double shaft_power = 2.5e6;                          ///< shaft power P [W]
  double propulsive_efficiency = 0.85;                 ///< eta = T V / P [-]
  double thrust = 0.0;                                 ///< thrust override; 0 = eta P / V [N]
  double rotation_rate = 106.81415022205297;           ///< propeller speed Omega [rad/s]
};

/// Half length of the swirl's rise through the disk, as a fraction of the propeller radius
/// R [-]. ASSUMPTION: half the blade chord of a Hamilton Standard 54H60 (about 0.4 m) over
/// R = 2.06 m; the swirl goes from 0 ahead of the blades to its full value behind them.
inline constexpr double kSwirlRampHalfLength = 0.1;

/// One propeller's slipstream: validated, immutable parameters (built at start-up by
/// MakePropellerSlipstream()). Steady in A: no State.
///
/// Model (per propeller; stations \f$ \xi \f$ along the free stream from the hub, radius
/// \f$ r \f$ from the slipstream's centre line):
///
/// 1. Momentum theory (actuator disk, Glauert): \f$ T = 2\rho A v_i (V + v_i) \f$, so
///    \f$ v_i = \tfrac12\big(-V + \sqrt{V^2 + 2T/(\rho A)}\big) \f$, the mean axial increment
///    over the disk, \f$ A = \pi R^2 \f$, \f$ T = \eta P / V \f$ unless thrust is given.
/// 2. Radial distribution: \f$ u_x(\xi, r) = \bar u(\xi)\, g(r / r_t(\xi)) \f$ with the shape
///    \f$ g(\eta) = C\, r^*\sqrt{1 - r^*} \f$, \f$ r^* = (\eta - \eta_h)/(1 - \eta_h) \f$
///    (\f$ \eta_h \f$ = hub radius / R; g = 0 on the spinner), normalised so that its area mean
///    \f$ \int_0^1 g\, 2\eta\, d\eta = 1 \f$: the mean over the disk is exactly \f$ v_i \f$.
///    This is the radial load distribution of the generalized actuator disk (G. R. Hough and
///    D. E. Ordway, Developments in Theoretical and Applied Mechanics 2 (1964) 317-336), the
///    usual choice of CFD propeller-disk models; its form — zero at the spinner, one maximum
///    at r* = 2/3 (0.75 R for the 54H60), zero at the tip — is the usual shape of measured
///    slipstream profiles (the seed's Fig. 4 "typical radial velocity distribution"), and it
///    makes the whole field continuous.
///    Development and contraction: \f$ \bar u(\xi) = v_i(1+\sigma) + (\bar u_w - 2 v_i)\,
///    \max(\sigma, 0)^2 \f$, \f$ \sigma = \xi/\sqrt{\xi^2 + R^2} \f$ (the on-axis law of the
///    uniform actuator disk: 0 far ahead, \f$ v_i \f$ at the disk), and the tube radius from
///    mass conservation \f$ r_t(\xi) = R\sqrt{(V + v_i)/(V + \bar u(\xi))} \f$. Far downstream
///    the mean \f$ \bar u_w \f$ and radius \f$ r_w \f$ satisfy mass and momentum conservation
///    exactly for the shaped profile: \f$ r_w^2 (V + \bar u_w) = R^2 (V + v_i) \f$ and
///    \f$ \int \rho (V + u_x) u_x\, dA = T \f$, i.e.
///    \f$ G_2 \bar u_w^2 + (V - 2 v_i)\bar u_w - 2 v_i V = 0 \f$ with
///    \f$ G_2 = \int_0^1 g^2\, 2\eta\, d\eta \f$. For a uniform profile (G2 = 1) this is the
///    classical \f$ \bar u_w = 2 v_i \f$, \f$ r_w = R\sqrt{(V+v_i)/(V+2v_i)} \f$; the shaped
///    profile changes both at second order, by \f$ O((G_2 - 1)\, v_i/V) \f$.
/// 3. Swirl from the torque \f$ Q = P/\Omega \f$: per stream tube (constant \f$ \eta \f$) the
///    angular momentum \f$ K(\eta) = r v_\theta = \kappa\, 2 u_d (V + u_d)/\Omega \f$,
///    \f$ u_d = v_i g(\eta) \f$ (the blade-element energy balance \f$ \Omega\, dQ = (V + u_d)\,
///    dT \f$ of propeller theory, Glauert), with \f$ \kappa \f$ set so that the angular-momentum
///    flux of the far wake \f$ \int \rho (V + u_x) K\, dA = Q \f$. K is conserved along each
///    tube (no torque acts downstream), so \f$ v_\theta = K/r \f$ grows as the tube contracts;
///    it rises smoothly from 0 to K over \f$ |\xi| \le \f$ kSwirlRampHalfLength R. The
///    slipstream turns with the propeller.
/// 4. Propagation direction (rigid-body mechanics of a rotating disk): a thin slice of the
///    slipstream is a rigid disk spinning at \f$ \omega_s = 2Q/(\dot m r_w^2) \f$ (the same
///    angular momentum per unit mass as the wake, \f$ \dot m = \rho A (V + v_i) \f$). Its axis
///    \f$ \mathbf n = \hat x_A + \theta_y \hat y_A + \theta_z \hat z_A \f$ leaves the disk along
///    the shaft (assumed parallel to \f$ x_T \f$) and is turned towards the free stream by the
///    aerodynamic moment, modelled as a spring-damper that would align a non-spinning slice
///    critically damped with time constant \f$ \tau = R/(V + v_i) \f$. Euler's equations for
///    a thin disk (\f$ I_a = 2 I_t \f$), small angles, \f$ z = \theta_y + i\theta_z \f$:
///    \f[ \ddot z + (2/\tau - 2 i s \omega_s)\dot z + z/\tau^2 = 0,\quad z(0) = z_0,\quad
///        \dot z(0) = 0 \f]
///    with s = +1 when the spin is along +n (counter-clockwise seen from behind), z_0 the
///    incidence of the shaft to the free stream. Solved in closed form; the centre line is
///    \f$ c(\xi) = c_0 + \xi \hat x_A + U_c \int_0^t z\, dt' \f$ (t = ξ/U_c,
///    U_c = V + v_i). Far downstream the centre line is offset by
///    \f$ U_c z_0 (2\tau - 2 i s \omega_s \tau^2) \f$: without spin \f$ 2R \f$ times the
///    incidence along the shaft's inclination, with spin that offset turned by
///    \f$ \arctan(s\,\omega_s \tau) \f$ about the free stream (the gyroscopic correction).
///    Ahead of the disk the centre line continues straight along the shaft.
///
/// Valid range: propellers in forward flight (V > 0), light to moderate disk loading, up to a
/// few tens of diameters aft (no mixing or decay of the slipstream is modelled), incidence of
/// the shaft below about 15 deg (small-angle step 4). Interaction with the wing and the wake
/// vortices is omitted. Real-time safe to evaluate (no allocation, noexcept).
struct PropellerSlipstream {
  Vec3 p_T_hub = Vec3::Zero();  ///< hub (disk centre) in T [m]
  double radius = 0.0;          ///< disk radius R [m]
  double hub_fraction = 0.0;    ///< eta_h = hub radius / R [-]
  double airspeed = 0.0;        ///< V [m/s]
  double density = 0.0;         ///< rho [kg/m^3]
  double thrust = 0.0;          ///< T [N]
  double torque = 0.0;          ///< Q = P / Omega [N m]
  double rotation_rate = 0.0;   ///< Omega [rad/s]
  double spin_forward = 1.0;    ///< +1 turning about +x_T (clockwise seen from behind), else -1
  double v_i = 0.0;             ///< mean axial increment over the disk [m/s]
  double u_wake = 0.0;          ///< mean axial increment far downstream u_w [m/s]
  double wake_radius = 0.0;     ///< far-wake tube radius r_w [m]
  double profile_scale = 0.0;   ///< normalisation C of g [-]
  double profile_g2 = 0.0;      ///< G2 = area mean of g^2 [-]
  double swirl_scale = 0.0;     ///< kappa [-]
  double spin_rate = 0.0;       ///< rigid-disk spin omega_s [rad/s]
  double tau = 0.0;             ///< alignment time constant R / (V + v_i) [s]
  double offset_bound = 0.0;    ///< bound of |U_c Phi(t)| over t >= 0 (offset per incidence) [m]
};

/// All propellers of the tanker.
struct SlipstreamParams {
  int count = 0;                                              ///< propellers in use [-]
  std::array<PropellerSlipstream, kMaxPropellers> propeller;  ///< (count) of them
};

/// Builds one propeller's slipstream from `spec` at `density` [kg/m^3] and `airspeed` [m/s].
/// Throws ConfigError when the thrust is zero or the result is not finite. Not real-time safe.
PropellerSlipstream MakePropellerSlipstream(const PropellerSpec& spec, double density,
                                            double airspeed);

/// All of the tanker's propellers (at most kMaxPropellers; more throw ConfigError). Not
/// real-time safe.
SlipstreamParams MakeSlipstreamParams(std::span<const PropellerSpec> propellers, double density,
                                      double airspeed);

/// Radial shape g(eta) of the axial increment, eta = r / r_t, area mean 1 [-]. Real-time safe.
double SlipstreamProfile(const PropellerSlipstream& p, double eta) noexcept;

/// Mean axial increment over the tube at station `xi` [m] aft of the disk [m/s]. Real-time safe.
double SlipstreamMeanAxial(const PropellerSlipstream& p, double xi) noexcept;

/// Tube radius r_t at station `xi` [m] [m]. Real-time safe.
double SlipstreamTubeRadius(const PropellerSlipstream& p, double xi) noexcept;

/// Angular momentum per unit mass r v_theta of stream tube eta far behind the blades
/// [m^2/s] (magnitude; the sense is the propeller's). Real-time safe.
double SlipstreamSwirlMoment(const PropellerSlipstream& p, double eta) noexcept;

/// Step 4: the integral \f$ \Phi(t) = \int_0^t \varphi \f$ and \f$ \varphi(t) \f$ of the unit
/// response of the slice's axis, for spin sign `s` (+1 along the aft axis) [s], [-].
/// Real-time safe.
void SlipstreamAxisResponse(const PropellerSlipstream& p, double s, double t,
                            std::complex<double>* phi, std::complex<double>* big_phi) noexcept;

/// Geometry of the tanker's air-relative frame A, as unit axes expressed in T.
struct FreeStreamAxes {
  Vec3 x_S_T = -Vec3::UnitX();  ///< aft along the free stream [-]
  Vec3 y_S_T = -Vec3::UnitY();  ///< z_A x x_A [-]
  Vec3 z_S_T = Vec3::UnitZ();   ///< down along gravity, normal to x_A [-]
};

/// Velocity increment [m/s] of one propeller's slipstream at `p_T` [m] (T, from the tanker
/// reference point), expressed in T. Real-time safe.
Vec3 PropellerSlipstreamVelocity(const PropellerSlipstream& p, const FreeStreamAxes& axes,
                                 const Vec3& p_T) noexcept;

/// Centre line of one propeller's slipstream at station `xi` [m] along x_A from the hub, in T
/// [m]. Real-time safe.
Vec3 SlipstreamCentreLine(const PropellerSlipstream& p, const FreeStreamAxes& axes,
                          double xi) noexcept;

/// Sum over all propellers [m/s], in T. Real-time safe.
Vec3 SlipstreamVelocity(const SlipstreamParams& params, const FreeStreamAxes& axes,
                        const Vec3& p_T) noexcept;

/// SlipstreamVelocity at each of `p_T` [m] into `v` [m/s] (same size; nothing is written
/// otherwise), bit-identical to it, with what depends only on the propellers and the axes (the
/// shaft incidence and the quick rejection's reach) computed once per call. Real-time safe.
void SlipstreamVelocities(const SlipstreamParams& params, const FreeStreamAxes& axes,
                          std::span<const Vec3> p_T, std::span<Vec3> v) noexcept;

}  // namespace aar
