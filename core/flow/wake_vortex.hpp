#pragma once
/// \file
/// The tanker's trailing wing-tip vortex pair (seed §2.1, Fig. 3; DESIGN §4.2).

#include "core/common/frames.hpp"

namespace aar {

/// Core model of a trailing vortex.
enum class VortexCoreModel {
  kBurnhamHallock,  ///< v = Gamma r / (2 pi (r^2 + r_c^2))
  kLambOseen,       ///< v = Gamma/(2 pi r) (1 - exp(-1.25643 r^2/r_c^2))
};

/// How the tanker's vortex pair drifts vertically with wake age.
enum class VortexDescentModel {
  kMutualInduction,  ///< w = Gamma0 / (2 pi b0) downward (the pair's mutual induction)
  kFixed,            ///< w = WakeVortexSpec::descent_rate: + down, 0, or - (upward)
};

/// What the vortex pair is built from: the tanker and the wake model (flow.tanker_wake.* and
/// tanker.* of the configuration).
struct WakeVortexSpec {
  double tanker_mass = 60000.0;  ///< gross mass (lift = weight unless lift_coefficient > 0) [kg]
  double wing_span = 40.41;      ///< wing span b [m]
  double mean_chord = 4.01;      ///< mean geometric chord [m]
  VortexCoreModel core_model = VortexCoreModel::kBurnhamHallock;  ///< core profile
  double core_radius = 0.5;                                       ///< initial core radius r_c [m]
  double spanwise_loading_factor = 0.785398163397448;             ///< b0/b, pi/4 elliptic [-]
  double lift_coefficient = 0.0;         ///< C_L on span x mean chord; 0 = lift equals weight [-]
  double eddy_viscosity_ratio = 2.0e-4;  ///< nu_t / Gamma0 of the core growth (Squire) [-]
  VortexDescentModel descent = VortexDescentModel::kMutualInduction;  ///< vertical drift model
  double descent_rate = 0.0;  ///< drift along gravity when descent is fixed, + down [m/s]
  double origin_x = -2.0;     ///< x in T where the lines leave the wing tips [m]
  double origin_z = -0.5;     ///< z in T where the lines leave the wing tips [m]
};

/// Validated, immutable parameters of the vortex pair. Build with MakeWakeVortexParams().
struct WakeVortexParams {
  VortexCoreModel core_model = VortexCoreModel::kBurnhamHallock;  ///< core profile
  double circulation = 0.0;     ///< Gamma0 = L / (rho V b0) [m^2/s]
  double vortex_spacing = 0.0;  ///< b0 = factor * b, distance between the two lines [m]
  double airspeed = 0.0;        ///< tanker true airspeed V (wake age = distance aft / V) [m/s]
  double core_radius0 = 0.0;    ///< core radius r_c at the wing (radius of peak velocity) [m]
  double eddy_viscosity = 0.0;  ///< nu_t of the core growth r_c^2 = r_c0^2 + 4 k nu_t t [m^2/s]
  double descent_rate = 0.0;    ///< drift along gravity, + down [m/s]
  double origin_x = 0.0;        ///< x of the lines' start in T (at the wing tips) [m]
  double origin_z = 0.0;        ///< z of the lines' start in T [m]
};

/// Lamb-Oseen constant k = 1.25643: with exp(-k r^2 / r_c^2) the tangential velocity peaks at
/// r = r_c (the root of 1 + 2k = e^k) [-].
inline constexpr double kLambOseenCoreConstant = 1.25643;

/// Builds the parameters from `spec` and the flight condition: lift L = m g (tanker mass) unless
/// spec.lift_coefficient > 0, then L = 1/2 rho V^2 b c C_L (reference area span times mean
/// chord). `density` [kg/m^3], `airspeed` [m/s]. Throws ConfigError when the result is unusable.
/// Not real-time safe.
WakeVortexParams MakeWakeVortexParams(const WakeVortexSpec& spec, double density, double airspeed);

/// Tangential velocity of one line vortex of circulation `gamma` [m^2/s] at radius `r` [m] from
/// its axis with core radius `r_c` [m] (2-D profile, no end effect) [m/s]. Burnham-Hallock:
/// \f$ v_\theta = \frac{\Gamma}{2\pi} \frac{r}{r^2 + r_c^2} \f$; Lamb-Oseen:
/// \f$ v_\theta = \frac{\Gamma}{2\pi r}\left(1 - e^{-k r^2/r_c^2}\right) \f$, k = 1.25643.
/// Both peak at r = r_c. Real-time safe.
double VortexTangentialVelocity(VortexCoreModel model, double gamma, double r, double r_c) noexcept;

/// Core radius after wake age `age` [s]: \f$ r_c = \sqrt{r_{c0}^2 + 4 k \nu_t t} \f$ [m]
/// (Lamb-Oseen diffusion with an eddy viscosity, Squire 1965). Real-time safe.
double VortexCoreRadius(const WakeVortexParams& params, double age) noexcept;

/// Centre of the right (`side` = +1) or left (-1) line at distance `d` [m] aft of its start
/// along x_S, in T [m] (the start itself for d <= 0). Real-time safe.
Vec3 WakeVortexCentre(const WakeVortexParams& params, double side, double d, const Vec3& x_S_T,
                      const Vec3& z_S_T) noexcept;

/// Velocity increment [m/s] of the vortex pair at `p_T` [m] (tanker body frame T, from the
/// tanker reference point), expressed in T. `x_S_T` and `z_S_T` are the unit axes of the
/// free-stream frame S in T (FreeStreamAxes of core/flow/flow_field.hpp: x aft along the free
/// stream, z toward gravity); S is not the hose frame A, whose x points forward.
///
/// Model. Two semi-infinite straight line vortices start at
/// \f$ o_\pm = (x_0, \pm b_0/2, z_0)_T \f$ and trail aft along \f$ \hat x_S \f$; at distance
/// \f$ d = (p - o)\cdot\hat x_S \f$ aft (wake age \f$ t = d/V \f$) the line has drifted
/// \f$ w t \f$ along \f$ \hat z_A \f$ and its core has grown to \f$ r_c(t) \f$. With \f$ h \f$
/// the distance of the point from the line in the plane normal to \f$ \hat x_S \f$,
/// \f[ \mathbf v = \pm\frac{\Gamma_0}{2\pi}\, \frac{f(h)}{h^2}\,
///     \frac{1}{2}\Big(1 + \frac{d}{\sqrt{d^2 + h^2}}\Big)\, \hat x_S \times \mathbf h \f]
/// where \f$ f \f$ is the core factor (Burnham-Hallock \f$ h^2/(h^2 + r_c^2) \f$, Lamb-Oseen
/// \f$ 1 - e^{-k h^2/r_c^2} \f$) and the last factor is the Biot-Savart end effect of a
/// semi-infinite line (1 far aft, 1/2 at the wing, 0 far ahead). The right (+y_T) vortex turns
/// with its vorticity along +x_S: downwash between the lines, upwash outboard. Γ0 = L/(ρ V b0)
/// (Kutta-Joukowski on the rolled-up pair, b0 = π b / 4 for elliptic loading). Sources: seed §2.1;
/// Burnham & Hallock, "Chicago monostatic acoustic vortex sensing system, Vol. IV: wake vortex
/// decay", US DOT Transportation Systems Center report (1982); Lamb, Hydrodynamics (1932)
/// §334a; Gerz, Holzäpfel & Darracq, Prog. Aerosp. Sci. 38 (2002) 181-208 (the descent
/// Γ0/(2π b0) and b0 = π b/4).
///
/// Valid range: behind and near the wing, wake ages well below the vortex lifetime (tens of
/// seconds), ground effect and the bound vortex omitted. Steady in A (no State, no time step).
/// Real-time safe (no allocation, noexcept).
Vec3 WakeVortexVelocity(const WakeVortexParams& params, const Vec3& p_T, const Vec3& x_S_T,
                        const Vec3& z_S_T) noexcept;

}  // namespace aar
