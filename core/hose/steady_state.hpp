#pragma once
/// \file
/// The nonlinear steady state of hose and basket (DESIGN §4.8): the towed-cable equilibrium in the
/// tanker's air-relative frame A, with a free end (the basket trails) or a held end (the basket on
/// a probe).

#include <functional>
#include <string>
#include <vector>

#include "core/common/frames.hpp"
#include "core/common/units.hpp"
#include "core/drogue/drogue_aero.hpp"
#include "core/hose/hose_loads.hpp"

namespace aar {

/// Steady towed-hose equilibrium (towed-cable equations), frame A.
///
/// Frame A (core/common/frames.hpp): origin at the hose exit, x forward along the tanker's
/// levelled heading, y right, z down along gravity; at zero sideslip the free stream runs along
/// -x. The air moves past the tanker at
/// \f$\mathbf U = -V(\cos\beta, \sin\beta, 0)\f$ (sideslip beta > 0: wind from the right), plus an
/// optional steady increment \f$\Delta\mathbf u(\mathbf p)\f$ (a wake); the hose and basket are at
/// rest in A, so \f$\mathbf U + \Delta\mathbf u\f$ is the velocity of the air relative to them.
///
/// With s the unstretched arc length from the root (s = 0) to the coupling point (s = L), the
/// internal force \f$\mathbf F = T\mathbf t\f$ (tension T, unit tangent t towards the drogue) and
/// the strain \f$\varepsilon = T/EA\f$, equilibrium of an element and its stretched length give
/// \f[ \frac{d\mathbf F}{ds} = -\mu g\,\hat{\mathbf g} - (1+\varepsilon)\,
///     \mathbf f_a(\mathbf U + \Delta\mathbf u(\mathbf p), \mathbf t), \qquad
///     \frac{d\mathbf p}{ds} = (1+\varepsilon)\,\mathbf t, \f]
/// with f_a the load per stretched length of seed eq. (1), (2) (HoseAeroLoad) and mu the mass per
/// unstretched length, g the (apparent) gravity and \f$\hat{\mathbf g}\f$ its direction in A:
/// \f$\hat{\mathbf z}\f$ in straight, unaccelerated flight; in a level turn or a speed change the
/// steady acceleration a of the exit tilts it, g \hat g = g_0 \hat z - a (the equilibrium of the
/// accelerating frame). Bending stiffness is neglected: its boundary layers have the length
/// \f$\sqrt{EI/T}\f$ (0.1-0.2 m for the default hose), well below the hose length.
/// End conditions: \f$\mathbf p(0) = 0\f$ and \f$\mathbf F(L) = \mathbf F_B + \mathbf F_P\f$,
/// F_B the basket's aerodynamic force at its trim attitude plus its weight (SolveDrogueTrim),
/// F_P the probe force on the coupling (zero for a free end).
///
/// Free end: F(L) is known, the system is integrated from the drogue to the root with the classical
/// fourth-order Runge-Kutta scheme at fixed step L/N; p(L) is found by fixed-point iteration on
/// the root closure p(0) = 0 (one pass in a position-independent flow). The observed order is 4
/// where the hose never lies along the flow; where it does (the default basket's lift bends the
/// hose end above the flow direction) eq. (2)'s |v_n| v_n is only C^1 and the order drops towards
/// 3 (default N = 600: 4e-9 m). Held end, p(L) given: a two-point problem; the unknown F(L) is
/// found by shooting on p(0) = 0 (dense Newton iteration with line search, SUNDIALS KINSOL), with
/// continuation from the free solution as fallback.
///
/// Sources: the towed-cable equations as in C. M. Ablow and S. Schechter, "Numerical simulation
/// of undersea cable dynamics", Ocean Engineering 10 (1983) 443-457; the elastic catenary of
/// H. M. Irvine, Cable Structures, MIT Press 1981, ch. 2; the critical angle of a towed cable,
/// E. E. Zajac, "Dynamics and kinematics of the laying and recovery of submarine cable", Bell
/// System Technical Journal 36 (1957) 1129-1207, §3.2.
///
/// Valid range: hose in tension everywhere (T > 0), strain below `max_strain`, basket trim in the
/// linear range of its coefficients. Step: h = L/N well below the length T/(df_n/dtheta) over
/// which the hose angle relaxes (about 4 m at the default drogue), default N = 600. Not real-time
/// safe: it allocates the result and may iterate; it is run off the real-time thread (start-up,
/// re-linearisation), and never throws.
struct SteadyStateParams {
  double length = 30.0;               ///< unstretched hose length L [m]
  double linear_density = 4.1;        ///< mass per unstretched length mu [kg/m]
  double axial_stiffness = 1.0e6;     ///< EA [N]
  HoseAeroParams hose_aero;           ///< eq. (1), (2)
  DrogueAeroParams drogue;            ///< eq. (3) and trim
  HoseAir air{0.905, 1.69e-5};        ///< ISA at 3048 m: density [kg/m^3], viscosity [Pa s]
  double airspeed = 110.0;            ///< true airspeed V [m/s]
  double sideslip = 0.0;              ///< tanker sideslip beta [rad]
  double gravity = kStandardGravity;  ///< magnitude g of the (apparent) gravity [m/s^2]
  /// Direction of the (apparent) gravity in A, unit [-]; +z in straight and level flight.
  Vec3 gravity_direction_A = Vec3::UnitZ();
  int steps = 600;                  ///< Runge-Kutta steps N along s [-]
  double max_strain = 0.05;         ///< largest accepted strain T/EA [-]
  int max_closure_iterations = 50;  ///< free end in a non-uniform flow [-]
  double closure_tolerance = 1e-9;  ///< |p(0)| accepted as closed [m]
};

/// Largest number of Runge-Kutta steps along the hose.
inline constexpr int kMaxSteadySteps = 100000;

/// Steady wind increment [m/s] in A at a point p_A [m] relative to the hose exit; empty = none.
using SteadyWind = std::function<Vec3(const Vec3& p_A)>;

/// Outcome of a steady-state solve.
enum class SteadyStatus {
  kOk,              ///< converged
  kUnreachable,     ///< held end: no equilibrium reaches the position
  kTensionLimit,    ///< strain above max_strain somewhere
  kSlack,           ///< tension vanished (the hose would buckle)
  kUnstableDrogue,  ///< no restoring basket moment (C_Malpha >= 0)
  kNoConvergence,   ///< iteration did not converge
  kNonFinite,       ///< the state turned non-finite
  kBadParams,       ///< parameters out of range (CheckSteadyStateParams)
};

/// The hose at one station s.
struct SteadySample {
  double s = 0.0;                   ///< unstretched arc length from the root [m]
  Vec3 p_A = Vec3::Zero();          ///< position relative to the exit [m]
  Vec3 tangent_A = Vec3::UnitX();   ///< unit tangent towards the drogue [-]
  double tension = 0.0;             ///< T [N]
  double dtension_ds = 0.0;         ///< dT/ds [N/m]
  double stretch = 1.0;             ///< 1 + T/EA, stretched per unstretched length [-]
  Vec3 curvature_A = Vec3::Zero();  ///< dt/d(stretched arc) [1/m]
  Vec3 v_rel_A = Vec3::Zero();      ///< air velocity relative to the hose [m/s]
  Vec3 aero_load_A = Vec3::Zero();  ///< f_a, per stretched length [N/m]
};

/// A solved steady state.
struct SteadyStateResult {
  SteadyStatus status = SteadyStatus::kNoConvergence;  ///< outcome
  std::string message;                ///< one line explaining a failure; "" when ok
  std::vector<SteadySample> samples;  ///< N + 1 stations, root (s = 0) to coupling (s = L)
  Vec3 p_drogue_A = Vec3::Zero();     ///< coupling point in A: (-trail, lateral, drop) [m]
  double tension_root = 0.0;          ///< T(0) [N]
  double tension_drogue = 0.0;        ///< T(L) [N]
  double root_angle = 0.0;            ///< tangent at the root below the horizontal [rad]
  double stretched_length = 0.0;      ///< L + integral of T/EA ds (integrated with p, F) [m]
  DrogueTrim drogue;                  ///< basket attitude and force at the coupling point
  Vec3 probe_force_A = Vec3::Zero();  ///< force of the probe on the coupling (held end) [N]
  int iterations = 0;                 ///< closure or Newton iterations [-]

  /// Trail: aft of the exit along the free stream [m].
  [[nodiscard]] double trail() const { return -p_drogue_A.x(); }
  /// Lateral: to the right of the exit [m].
  [[nodiscard]] double lateral() const { return p_drogue_A.y(); }
  /// Drop: below the exit [m].
  [[nodiscard]] double drop() const { return p_drogue_A.z(); }
  /// True when the solve succeeded.
  [[nodiscard]] bool ok() const { return status == SteadyStatus::kOk; }
};

/// "" when `params` are usable, otherwise one line naming the first bad value.
std::string CheckSteadyStateParams(const SteadyStateParams& params);

/// The free-end steady state (basket trailing). Never throws.
SteadyStateResult SolveFreeSteadyState(const SteadyStateParams& params,
                                       const SteadyWind& wind_A = {});

/// The held-end steady state: the coupling point at `p_hold_A` [m] relative to the exit.
/// Never throws; kUnreachable when no equilibrium reaches the position.
SteadyStateResult SolveHeldSteadyState(const SteadyStateParams& params, const Vec3& p_hold_A,
                                       const SteadyWind& wind_A = {});

/// Name of a status, e.g. "unreachable".
const char* SteadyStatusName(SteadyStatus status);

}  // namespace aar
