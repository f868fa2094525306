#pragma once
/// \file
/// The modal hose-basket model of seed §2.4 (eq. (5)–(10)), linearised about the steady state.
///
/// Kinematics. With s the unstretched arc length, u = s/L, the steady shape r_0(s) in frame A and
/// its parallel-transport (Bishop) frame e_t = t_0, e_n, e_b = t_0 x e_n (e_n starts in the
/// vertical plane of the root tangent and is carried along without twist, so
/// e_t' = \kappa = \kappa_n e_n + \kappa_b e_b and e_d' = -\kappa_d e_t for d = n, b), the hose is
///   r(s, t) = r_0(s) + \sum_k c_{t,k}(t) B_{t,k}(u) e_t(s)                          (seed (6))
///           + \sum_{d \in \{n,b\}} \sum_k c_{d,k}(t) [B_{d,k}(u) e_d(s) + U_{d,k}(s) e_t(s)]
/// with B_{t,k} the axial and B_{n,k} = B_{b,k} the bending functions of seed (7)
/// (core/hose/basis.hpp; or the normal modes of the tensioned hose), and the basket, pinned at
/// the coupling point x_0 = r(L), turned from its trim attitude by a small rotation
/// \theta = \theta_1 e_1 + \theta_2 e_2 about two axes normal to its trim axis. The coordinates
/// are q = (c_t, c_n, c_b, \theta_1, \theta_2).
///
/// Membrane locking and the inextensional companions. A displacement u e_t + w_n e_n + w_b e_b
/// strains the hose by t_0 . \delta r' = u' - \kappa_n w_n - \kappa_b w_b: on the curved steady
/// shape a transverse motion stretches the hose unless the tangential motion u = \int \kappa_d w_d
/// ds goes with it. With seed (6) as it stands, the few axial functions (all with B'(1) = 0) cannot
/// follow that u for every transverse function, so each in-plane function carries a strain
/// residual whose energy grows with EA: the in-plane modes stiffen without bound (0.31 Hz at
/// EA = 1e7 N, 0.43 Hz at 1e10 N for a 23 m hose, against an EA-independent limit): the membrane
/// locking of curved elements, which cannot bend without stretching (H. Stolarski and
/// T. Belytschko, "Shear and membrane locking in curved C0 elements", Comput. Methods Appl. Mech.
/// Eng. 41 (1983) 279-296). The remedy used here gives every
/// transverse function its inextensional tangential companion
///   U_{d,k}(s) = \int_0^s \kappa_d(\sigma) B_{d,k}(\sigma/L) d\sigma,   d = n, b,
/// the tangential motion that inextensibility ties to it (the compatibility condition of the
/// inextensible cable, H. M. Irvine, Cable Structures, 1981, ch. 3: u' = \kappa w), so that each
/// transverse trial function is free of first-order strain whatever EA is: with U' = \kappa_d B
/// taken at the quadrature points from the same \kappa as the kinematics, the cancellation is exact
/// to rounding. The axial functions then carry only the extension (the strain T/EA and its
/// dynamics), and the transverse elastic stiffness is the geometric one, T \int (w' + \kappa u)^2
/// (with the bending one), for every EA. The free end (the basket) leaves U(L) unconstrained, so no
/// transverse motion is excluded. Chosen over a static condensation of the axial coordinates (it
/// removes the fast axial modes but keeps the locked energy of a span that cannot represent u) and
/// over a mixed formulation with the tension as a field (it needs an inf-sup-stable pair of spaces
/// and makes the very stiff limit a differential-algebraic system); the companions keep the size
/// and the order of the coordinates and the model stays an ODE with the same matrices. The bending
/// term uses B_{d,k}'' only: the companion's tangential curvature change is \kappa_d' B, of the
/// frame- derivative order neglected below.
///
/// Dynamics. Virtual work of every load over the Galerkin test functions \partial r/\partial q_j
/// gives generalised forces Q(q, \dot q), and the kinetic energy of hose (\mu) and basket (mass
/// m at its CG, inertia I_cg) the mass matrix M, so that M \ddot q = Q:
///   Q_j = -\int \partial_j r' \cdot F(r') ds - EI \int \partial_j r'' \cdot r'' ds
///         + \int \partial_j r \cdot [ |r'| f_a(v_rel, r'/|r'|) + \mu g ] ds
///         + \partial_j x_0 \cdot F_b + \partial_j r_{cg} \cdot m g + \partial_j \theta \cdot M_0,
/// with the internal force F = EA(|r'| - 1) r'/|r'| (axial strain, seed (4)), the hose loads
/// f_a of seed (1)(2) per stretched length, the basket force F_b and moment M_0 about x_0 of
/// seed (3) and (9), and gravity (seed (5)). The weak form of seed (5) with the basket's force
/// equation (10) closes the end: the basket's translational mass sits in M at s = L, so hose and
/// basket are one monolithic system (no exchange of F_0 and \ddot x_0 within a step).
///
/// Linearisation (the paper: "linearized around the steady state solution"): K = -\partial Q /
/// \partial q and C = -\partial Q/\partial\dot q at q = 0 by central differences of the
/// nonlinear Q above — so the geometric stiffness of the steady tension, the coupling through the
/// curved steady shape (e_d' terms of r'), the elastic (EA, EI) stiffness and the aerodynamic
/// stiffness and damping all come from the loads themselves. Bending uses
/// r'' ~ r_0'' + \sum c B''/L^2 e_d (frame derivatives neglected in EI terms: EI/(T L^2) ~ 1e-5).
/// The residual Q(0, 0) of the discretised steady state is removed so that q = 0 is an exact
/// equilibrium. M \ddot q + C \dot q + K q = R(q, \dot q) with the explicit remainder
///   R = [Q_a(q, \dot q; v) - Q_a(0, 0; v_0) + K_a q + C \dot q] + Q_inertial + Q_contact,
/// Q_a the aerodynamic part at the current air velocity v (vortex, slipstream, bow wave,
/// turbulence at the current shape), Q_inertial the loads of the accelerating, turning frame A.
///
/// Tension (the axial force balance, "stress recovery by equilibrium"): the internal force at s
/// balances everything beyond it,
///   F(s) = F_b + m (g - a_cg) + F_contact + \int_s^L [f_a + \mu (g - a)] d\sigma,
/// a the acceleration of the hose element (frame A's motion plus \ddot r) and a_cg the basket's,
/// and T(s) = T_0(s) + t_0(s) . (F(s) - F_0(s)) (first order about the steady tension T_0 and the
/// steady balance F_0, so that a rigid turn of the hose leaves T unchanged). It is taken from the
/// displacement field and its accelerations, which converge with the transverse functions, not
/// from EA times the strain of the few axial functions, which converges slowly and carries EA's
/// full weight (all the axial functions of seed (7) have B_{t,k}'(1) = 0 at the free end, where
/// the dynamic tension of the basket's drag acts).
///
/// Sources: seed §2.4; the weak form and Rayleigh–Ritz as in Meirovitch, Principles and
/// Techniques of Vibrations (1997); the towed-cable linearisation as in Ablow & Schechter (1983).
/// Valid range: displacements small against the hose length (|c| up to a few metres), the basket
/// within ~20 deg of trim, the hose in tension. Time step: M, K, C are integrated implicitly
/// (L-stable), so the axial modes, which stiffen with EA (first one ~ sqrt(EA/(L m)), 1.2e4 rad/s
/// at EA = 1e11 N for a 23 m hose with a 29.5 kg basket), set no limit. Building is not real-time
/// safe; the force evaluations are (noexcept, no allocation).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/common/frames.hpp"
#include "core/drogue/drogue_aero.hpp"
#include "core/hose/basis.hpp"
#include "core/hose/galerkin.hpp"
#include "core/hose/hose_loads.hpp"
#include "core/hose/steady_state.hpp"

namespace aar {

/// Largest number of generalised coordinates: three directions plus two basket rotations.
inline constexpr int kMaxModalCoordinates = 3 * kMaxModesPerDirection + 2;
/// A vector over the generalised coordinates (n) [m or rad].
using CoordinateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxModalCoordinates, 1>;
/// A vector of one value per quadrature point (n_quad).
using PointVector = QuadratureVector;

/// Which functions span each direction.
enum class ModalBasisKind {
  kEigenfunctions,  ///< seed eq. (7): string (axial) and beam (bending) eigenfunctions
  kNormalModes,     ///< normal modes of the tensioned transverse hose operator
};

/// Parameters of the modal model (validated, immutable).
struct ModalModelParams {
  SteadyStateParams steady;         ///< hose, basket aerodynamics, air, flight condition
  double bending_stiffness = 30.0;  ///< EI [N m^2]
  RootCondition root = RootCondition::kPinned;  ///< root condition of the bending functions
  ModalBasisKind basis = ModalBasisKind::kEigenfunctions;  ///< basis family
  int axial_functions = 6;                                 ///< functions along the tangent [-]
  int lateral_functions = 12;  ///< functions per transverse direction [-]
  int quadrature_points = 0;   ///< 0: from the bases (core/hose/galerkin.hpp) [-]
  Vec3 inertia_cg_D =
      Vec3(1.3, 1.0, 1.0);         ///< basket [Ixx, Iyy, Izz] about its CG, D axes [kg m^2]
  double canopy_offset = 0.6;      ///< where the basket's relative wind is taken, aft of x0 [m]
  double fd_step_position = 1e-6;  ///< central-difference step in q [m, rad]
  double fd_step_velocity = 1e-4;  ///< central-difference step in q dot [m/s, rad/s]
  /// true: every transverse function carries its inextensional tangential companion U_{d,k} (the
  /// locking-free kinematics of the file comment); false: the bare functions of seed (6), which
  /// lock for stiff hoses (kept for comparison) [-].
  bool inextensional_companions = true;
};

/// The hose at the quadrature points for some q, q dot (scratch of the force evaluations).
struct ModalShape {
  std::array<Vec3, kMaxQuadraturePoints> r{};      ///< position in A [m]
  std::array<Vec3, kMaxQuadraturePoints> dr_ds{};  ///< r' [-]
  std::array<Vec3, kMaxQuadraturePoints> r_dot{};  ///< velocity relative to A [m/s]
  std::array<Vec3, kMaxQuadraturePoints> d2r{};    ///< r'' for the bending term [1/m]
  Vec3 x0 = Vec3::Zero();                          ///< coupling point [m]
  Vec3 x0_dot = Vec3::Zero();                      ///< its velocity relative to A [m/s]
  Vec3 axis_D = Vec3::UnitX();                     ///< basket forward axis [-]
  Vec3 omega_D = Vec3::Zero();  ///< basket angular velocity relative to A, in A [rad/s]
};

/// The air and the frame's motion as the hose sees them during one step.
struct ModalLoadsInput {
  /// Air velocity relative to frame A's translating origin, in A, at the quadrature points
  /// (free stream included) [m/s].
  std::array<Vec3, kMaxQuadraturePoints> air_A{};
  Vec3 air_basket_A = Vec3::Zero();     ///< the same at the coupling point [m/s]
  Vec3 a_origin_A = Vec3::Zero();       ///< acceleration of A's origin (the exit), in A [m/s^2]
  Vec3 w_A = Vec3::Zero();              ///< angular velocity of A, in A [rad/s]
  Vec3 dw_A = Vec3::Zero();             ///< its rate [rad/s^2]
  Vec3 contact_force_A = Vec3::Zero();  ///< contact force on the basket (docking) [N]
  Vec3 contact_point_A = Vec3::Zero();  ///< where it acts, from the coupling point [m]
  double density = 0.0;                 ///< air density [kg/m^3]
  /// Generalised loads of the moving frame and of contact, evaluated once per frame at its start
  /// (FrameAndContactForces) and held over it (n) [N, N m].
  CoordinateVector frame_forces = CoordinateVector::Zero(kMaxModalCoordinates);
};

/// The least tension along the hose to second order in the displacement
/// (ModalModel::LeastTension).
struct LeastTensionEstimate {
  double tension_N = 0.0;  ///< the least tension over the quadrature points [N]
  double share = 1.0;      ///< the least of tension over steady tension there [-]
  double s_m = 0.0;        ///< the arc length of the point of least share [m]
};

/// The linearised model: matrices, steady data at the quadrature points, and the forces.
class ModalModel {
 public:
  /// Bases, quadrature, steady data, mass and (by central differences of the nonlinear forces)
  /// stiffness and damping. `steady` must be ok(). Throws std::invalid_argument. Not real-time
  /// safe.
  ModalModel(const ModalModelParams& params, const SteadyStateResult& steady);

  /// Number of generalised coordinates n [-].
  [[nodiscard]] int size() const noexcept { return n_; }
  /// Functions per direction (t, n, b) [-].
  [[nodiscard]] const std::array<int, 3>& functions() const noexcept { return n_dir_; }
  /// Mass matrix M (n x n) [kg, kg m, kg m^2].
  [[nodiscard]] const Eigen::MatrixXd& mass() const noexcept { return mass_; }
  /// Stiffness K = K_elastic + K_aero (n x n) [N/m ...].
  [[nodiscard]] const Eigen::MatrixXd& stiffness() const noexcept { return stiffness_; }
  /// Elastic and gravity part of K (n x n).
  [[nodiscard]] const Eigen::MatrixXd& elastic_stiffness() const noexcept { return k_elastic_; }
  /// Aerodynamic part of K (n x n).
  [[nodiscard]] const Eigen::MatrixXd& aero_stiffness() const noexcept { return k_aero_; }
  /// Damping C (n x n) [N s/m ...].
  [[nodiscard]] const Eigen::MatrixXd& damping() const noexcept { return damping_; }
  /// M^{-1} (n x n).
  [[nodiscard]] const Eigen::MatrixXd& mass_inverse() const noexcept { return mass_inverse_; }
  /// First-order matrix A of y = (q, q dot): [[0, I], [-M^-1 K, -M^-1 C]] (2n x 2n).
  [[nodiscard]] Eigen::MatrixXd FirstOrderMatrix() const;
  /// The steady state it is linearised about.
  [[nodiscard]] const SteadyStateResult& steady() const noexcept { return steady_; }
  /// Parameters.
  [[nodiscard]] const ModalModelParams& params() const noexcept { return params_; }
  /// Number of quadrature points [-].
  [[nodiscard]] int points() const noexcept { return n_quad_; }
  /// Steady air velocity relative to A at the quadrature points and at the basket [m/s].
  [[nodiscard]] const ModalLoadsInput& steady_air() const noexcept { return steady_input_; }

  /// Hose and basket kinematics for q, q dot (n each); `with_bending` also fills d2r (only the
  /// elastic forces need it). Real-time safe.
  void Shape(const double* q, const double* q_dot, ModalShape& out,
             bool with_bending = true) const noexcept;
  /// Position in A [m] of the hose at arc length s [m] for q (n). Real-time safe.
  [[nodiscard]] Vec3 PointAt(const double* q, double s) const noexcept;
  /// Root tension [N] from the axial force balance of the file comment for the shape of (q,
  /// q dot) (Shape(), `shape`) under `in`, with the accelerations of the linear model eliminated:
  /// the loads weighted by precomputed fields, so that it costs one evaluation of the aerodynamic
  /// loads; equal to AccelerationsAndRootTension()'s to rounding. Real-time safe.
  [[nodiscard]] double RootTension(const ModalShape& shape, const double* q,
                                   const ModalLoadsInput& in) const noexcept;
  /// Accelerations q'' (n) of the linear model at (q, q dot) under `in`,
  ///   M q'' = -K_el q + Q_a(q, q dot; in) - Q_a(0, 0; steady) + Q_f(q, q dot; in),
  /// with the aerodynamic loads Q_a (nonlinear, at the air of `in`) and the frame and contact
  /// loads Q_f both evaluated at this state (not taken from in.frame_forces), and the root
  /// tension [N] from the axial force balance of the file comment, which is returned. `scratch`
  /// receives the shape. Real-time safe.
  double AccelerationsAndRootTension(const double* q, const double* q_dot,
                                     const ModalLoadsInput& in, ModalShape& scratch,
                                     double* q_ddot) const noexcept;
  /// Tension [N] at `count` arc lengths `s` [m] from the axial force balance, for (q, q dot) and
  /// their accelerations q'' (AccelerationsAndRootTension) under `in`: the hose loads between
  /// s and L by the integral of their Legendre interpolant through the quadrature points.
  /// `scratch` receives the shape. Real-time safe (O(n_quad^2) per point).
  void TensionAlong(const double* q, const double* q_dot, const double* q_ddot,
                    const ModalLoadsInput& in, const double* s, int count, double* tension,
                    ModalShape& scratch) const noexcept;
  /// The tension along the hose to second order in the displacement (an analysis of where the
  /// linear model leaves its validity; not a validity flag: measured in docs/validation.md
  /// section 5, the cross term of a large slow swing's slope with the small slope accelerations
  /// of the higher functions drives it below zero where the nonlinear reference stays taut). The
  /// hose is taken as inextensible at second order (its strain T / EA ~ 1e-4 against the squared
  /// slopes of its transverse motion): a transverse slope \delta r'_\perp (the part of r' - r_0'
  /// across t_0) draws every point towards the root by \Delta(s) = \int_0^s |\delta r'_\perp|^2 / 2
  /// d\sigma, the shortening that the linear kinematics leaves out, and that motion's acceleration
  ///   \ddot\Delta(s) = \int_0^s (|\delta \dot r'_\perp|^2
  ///                                + \delta r'_\perp . \delta \ddot r'_\perp) d\sigma
  /// (the linear model's accelerations q'', AccelerationsAndRootTension) must be given by the
  /// tension: the hose's inertia gains \mu \ddot\Delta t_0 and the basket's m \ddot\Delta(L)
  /// t_0(L). The tension follows from the string's tangential balance T' = t . (\mu a - f) on the
  /// displaced tangent t = r'/|r'| (not on t_0, which TensionAlong keeps to first order), each
  /// load on its own point's tangent, from the basket's pull t(L) . F(L) inwards. Both added terms
  /// are second order, so at small motion T is the linear model's tension; they grow with the
  /// square of the transverse slope and of the frequency (a wave of slope w' at angular
  /// frequency \omega shortens the hose at 2 \omega), as the slack and snatch of a stiff hose in
  /// the nonlinear reference do. The least of T over the
  /// quadrature points and of its share of the steady tension there is returned (the integrals
  /// by the midpoint sums of the quadrature weights along the ordered points). For a soft hose
  /// (EA not large against T / |\delta r'_\perp|^2) part of the shortening is taken up by strain,
  /// so the estimate errs towards slack. `scratch` receives the shape of (q, q dot). Real-time
  /// safe.
  [[nodiscard]] LeastTensionEstimate LeastTension(const double* q, const double* q_dot,
                                                  const ModalLoadsInput& in,
                                                  ModalShape& scratch) const noexcept;
  /// The coefficients as an image generator reads them (n - 2 translational ones, t, n, b): the
  /// description of a HoseModel has only the functions B_{d,k} e_d, so the companions' tangential
  /// motion is carried into the tangent coefficients, c_t + G_n c_n + G_b c_b, G_d the mass-
  /// weighted least-squares fit of U_{d,k} by the axial functions that is exact at the coupling
  /// point (the hose drawn ends at the basket; inside, a residual tangential motion only slides
  /// points along the drawn curve, a second-order change of its shape). The same linear map
  /// takes q dot to the published rates. Real-time safe.
  void PublishedCoefficients(const double* q, double* c_out) const noexcept;
  /// Tangential companion U_{d,k}(s) [m per unit coefficient] of transverse function k of
  /// direction d (1 n, 2 b) at arc length s [m]; 0 for d = 0 or without companions. Real-time
  /// safe.
  [[nodiscard]] double Companion(int direction, int k, double s) const noexcept;

  /// Nonlinear elastic and gravity generalised forces (n) [N, N m]. Real-time safe.
  void ElasticForces(const ModalShape& shape, double* q_out) const noexcept;
  /// Generalised forces (n) [N, N m] of loads on the hose: `point_A` at the quadrature points
  /// (per unit unstretched length [N/m]) and `end_A` at the coupling point [N], projected on the
  /// trial functions (companions included); the basket rotations get 0. Real-time safe.
  void ProjectLoads(const Vec3* point_A, const Vec3& end_A, double* q_out) const noexcept;
  /// Nonlinear aerodynamic generalised forces (hose and basket) (n). Real-time safe.
  void AeroForces(const ModalShape& shape, const ModalLoadsInput& in, double* q_out) const noexcept;
  /// Loads of the moving frame and of contact (n). Real-time safe.
  void FrameAndContactForces(const ModalShape& shape, const ModalLoadsInput& in,
                             double* q_out) const noexcept;
  /// The explicit remainder R (n) of the file comment, with the frame and contact loads taken
  /// from in.frame_forces. Real-time safe.
  void Remainder(const double* q, const double* q_dot, const ModalLoadsInput& in,
                 ModalShape& scratch, double* r_out) const noexcept;

  /// Re-expresses the state (q, q dot) of `previous` (a model of the same configuration, so of
  /// the same function counts, linearised about another steady state) in this model's
  /// coordinates, so that hose and basket continue where they are. Same hose length: the hose
  /// positions and velocities of `previous` at this model's quadrature points, minus this steady
  /// shape, are projected onto this basis by the mass-weighted least squares
  ///   min_c  \int \mu |\sum c B e - f|^2 ds + m |\sum c B(1) e(L) - f(L)|^2
  /// whose normal matrix is the translational block of M (factorised at construction); the
  /// basket rotations are the rotation from this trim axis to the basket axis of `previous`
  /// (its roll about the axis is not a coordinate of either model) and its angular velocity
  /// across that axis. The axial coordinates are then corrected so that the linear axial strain
  /// (Strains) and its rate at the quadrature points are those of `previous` (the quadrature-
  /// weighted least squares over the axial functions, whose strain is B'/L): the positions carry
  /// the strain only in their tiny axial part, and the tension and the axial modes would feel
  /// its residue as EA times it. A different length: the hose coefficients are carried over
  /// unchanged in u = s/L (a physical projection would force the strain Delta L / L into the
  /// hose), the basket as above. `scratch` is overwritten. `fit_out`, when given (2n), receives
  /// what the strain fit added to (q, q dot): zero but for the axial coefficients, and zero for
  /// a different length. Real-time safe (no allocation).
  void AdoptCoordinates(const ModalModel& previous, const double* q_prev, const double* v_prev,
                        double* q_out, double* v_out, ModalShape& scratch,
                        double* fit_out = nullptr) const noexcept;
  /// The linear model's axial strain t_0 . r' - 1 and its rate t_0 . (r dot)' at the quadrature
  /// points (n_quad) for (q, q dot) [-, 1/s] (t_0 the steady tangent: the strain whose EA times
  /// is the model's axial force). `scratch` is overwritten. Real-time safe.
  void Strains(const double* q, const double* v, ModalShape& scratch, PointVector& strain,
               PointVector& rate) const noexcept;
  /// The mass-weighted least-squares coefficients (n - 2 translational ones) of a vector field
  /// `field_A` given at the quadrature points (n_quad) and `end_A` at the coupling point [m or
  /// m/s]; the basket rotations are not touched. Real-time safe.
  void ProjectTranslation(const Vec3* field_A, const Vec3& end_A, double* q_out) const noexcept;
  /// Steady position in A of quadrature point i [m].
  [[nodiscard]] const Vec3& SteadyQuadraturePoint(int i) const noexcept {
    return r0_[static_cast<std::size_t>(i)];
  }
  /// Hose length L [m].
  [[nodiscard]] double length() const noexcept { return length_; }

  /// Arc length of quadrature point i [m].
  [[nodiscard]] double ArcLength(int i) const noexcept { return s_(i); }
  /// Basis function values B_{d,k}(u) for direction d (0 t, 1 n, 2 b) at u in [0, 1] [-].
  [[nodiscard]] double BasisValue(int direction, int k, double u) const noexcept;
  /// The bases (t, n, b).
  [[nodiscard]] const std::vector<Basis>& bases() const noexcept { return bases_; }
  /// Steady frame vector e_d (0 t, 1 n, 2 b) in A at arc length s [m].
  [[nodiscard]] Vec3 FrameVector(int direction, double s) const noexcept;
  /// Steady position in A at arc length s [m].
  [[nodiscard]] Vec3 SteadyPoint(double s) const noexcept;
  /// Basket forward axis at trim, in A [-].
  [[nodiscard]] const Vec3& trim_axis() const noexcept { return axis0_; }
  /// Axes of the two basket rotations, in A [-].
  [[nodiscard]] const std::array<Vec3, 2>& rotation_axes() const noexcept { return e_rot_; }

  // The quadrature data of the force evaluations, for evaluators built on this model
  // (core/hose/modal_remainder.hpp).
  /// Quadrature weight of point i: w_i L, summing to L [m].
  [[nodiscard]] double QuadratureWeight(int i) const noexcept { return w_ds_(i); }
  /// Steady frame vector e_d (0 t, 1 n, 2 b) at quadrature point i, in A [-].
  [[nodiscard]] const Vec3& QuadratureFrame(int direction, int i) const noexcept {
    return Direction(direction, static_cast<std::size_t>(i));
  }
  /// Steady curvature dt/ds per unstretched length at quadrature point i, in A [1/m].
  [[nodiscard]] const Vec3& QuadratureCurvature(int i) const noexcept {
    return kappa_[static_cast<std::size_t>(i)];
  }
  /// Steady stretch |r_0'| at quadrature point i [-].
  [[nodiscard]] double QuadratureStretch(int i) const noexcept { return stretch0_(i); }
  /// B_{d,k}(u_i) of direction d at the quadrature points (n_quad x n_d) [-].
  [[nodiscard]] const SampleMatrix& QuadratureBasis(int direction) const noexcept {
    return b_[static_cast<std::size_t>(direction)];
  }
  /// B_{d,k}'(u_i) / L of direction d at the quadrature points (n_quad x n_d) [1/m].
  [[nodiscard]] const SampleMatrix& QuadratureBasisSlope(int direction) const noexcept {
    return db_[static_cast<std::size_t>(direction)];
  }
  /// B_{d,k}(1) of direction d (n_d) [-].
  [[nodiscard]] const ModalVector& EndBasis(int direction) const noexcept {
    return b_end_[static_cast<std::size_t>(direction)];
  }
  /// Steady frame vector e_d at the coupling point, in A [-].
  [[nodiscard]] const Vec3& EndFrame(int direction) const noexcept {
    return e_end_[static_cast<std::size_t>(direction)];
  }
  /// true when the transverse functions carry their inextensional companions [-].
  [[nodiscard]] bool companions() const noexcept { return params_.inextensional_companions; }
  /// Companions U_{d,k}(s_i) of direction d (1 n, 2 b) at the quadrature points (n_quad x n_d;
  /// zero without companions) [m].
  [[nodiscard]] const SampleMatrix& QuadratureCompanion(int direction) const noexcept {
    return cu_[static_cast<std::size_t>(direction)];
  }
  /// Curvature component \kappa . e_d of direction d (1 n, 2 b) at the quadrature points, the
  /// companion's slope per unit B: U_{d,k}' = (\kappa . e_d) B_{d,k} (n_quad; zero without
  /// companions) [1/m].
  [[nodiscard]] const PointVector& QuadratureCompanionCurvature(int direction) const noexcept {
    return kappa_d_[static_cast<std::size_t>(direction)];
  }
  /// Companions U_{d,k}(L) of direction d (1 n, 2 b) at the coupling point (n_d; zero without
  /// companions) [m].
  [[nodiscard]] const ModalVector& EndCompanion(int direction) const noexcept {
    return cu_end_[static_cast<std::size_t>(direction)];
  }
  /// First coordinate of direction d in q [-].
  [[nodiscard]] int DirectionOffset(int direction) const noexcept {
    return offset_[static_cast<std::size_t>(direction)];
  }
  /// The aerodynamic forces Q_a(0, 0) at the steady air (n) [N, N m].
  [[nodiscard]] const CoordinateVector& steady_aero_forces() const noexcept { return q_aero0_; }

 private:
  struct SteadyAt {
    Vec3 r, t, n, b, kappa;  // position, frame, dt/ds
    double tension, stretch;
  };
  [[nodiscard]] SteadyAt Interpolate(double s) const noexcept;
  // curvature component kappa . e_d at arc length s (d = 1, 2) [1/m]
  [[nodiscard]] double CurvatureComponent(int d, double s) const noexcept;
  void BuildCompanions();
  void BuildMass();
  void BuildPublication();
  void BuildTensionWeights();
  // per-point aerodynamic loads (per unstretched length) and the basket's loads
  void PointAeroLoads(const ModalShape& shape, const ModalLoadsInput& in,
                      std::array<Vec3, kMaxQuadraturePoints>& f,
                      DrogueAeroLoads& basket) const noexcept;
  // generalised forces of per-direction projections: value[d](i) multiplies the d-component of
  // the virtual displacement at point i, slope[d](i) the d-component of its r' without the
  // frame-rotation terms, end[d] the d-component at the coupling point (weights included)
  void Project(const std::array<PointVector, 3>& value, const std::array<PointVector, 3>* slope,
               const std::array<double, 3>& end, double* q_out) const noexcept;
  // the accelerations q'' (n) of AccelerationsAndRootTension, with the shape of (q, q dot) in
  // `shape` and its aerodynamic loads in `f` and `basket`
  void Accelerations(const double* q, const double* q_dot, const ModalLoadsInput& in,
                     ModalShape& shape, std::array<Vec3, kMaxQuadraturePoints>& f,
                     DrogueAeroLoads& basket, double* q_ddot) const noexcept;
  // the loads of the force balance F(s) of the file comment minus those of the steady state:
  // per unit length at the quadrature points [N/m] (weights not applied) and at the end [N]
  void BalanceLoads(const ModalShape& shape, const std::array<Vec3, kMaxQuadraturePoints>& f,
                    const DrogueAeroLoads& basket, const double* q_ddot, const ModalLoadsInput& in,
                    std::array<Vec3, kMaxQuadraturePoints>& point, Vec3& end) const noexcept;

  ModalModelParams params_;
  SteadyStateResult steady_;
  std::vector<Basis> bases_;  // t, n, b
  std::array<int, 3> n_dir_{};
  std::array<int, 3> offset_{};
  int n_ = 0;
  int n_quad_ = 0;
  double length_ = 0.0;
  std::vector<Vec3> frame_n_;  // parallel-transport normal at each steady sample
  // quadrature data (n_quad)
  PointVector s_, w_ds_, stretch0_, tension0_;
  std::array<Vec3, kMaxQuadraturePoints> r0_{}, e_t_{}, e_n_{}, e_b_{}, kappa_{};
  // the steady frame's unit vector of direction d (0 t, 1 n, 2 b) at quadrature point k
  const Vec3& Direction(int d, std::size_t k) const noexcept {
    return d == 0 ? e_t_[k] : (d == 1 ? e_n_[k] : e_b_[k]);
  }
  // basis values at the quadrature points per direction: B, B'/L, B''/L^2 (n_quad x n_d)
  std::array<SampleMatrix, 3> b_, db_, ddb_;
  std::array<ModalVector, 3> b_end_;  // B_{d,k}(1)
  // inextensional companions of the transverse directions (d = 1, 2; entry 0 unused): U_{d,k}
  // at the quadrature points (n_quad x n_d) [m], kappa . e_d there [1/m], U_{d,k}(L) [m], and
  // U_{d,k} at the steady samples (n_samples x n_d, row-major) for PointAt [m]
  std::array<SampleMatrix, 3> cu_;
  std::array<PointVector, 3> kappa_d_;
  std::array<ModalVector, 3> cu_end_;
  std::array<std::vector<double>, 3> companion_table_;
  // published tangent coefficients per transverse coefficient (n_t x n_d, d = 1, 2) [-]
  std::array<Eigen::MatrixXd, 3> publish_;
  // the loads of the force balance at rest: per unit length at the quadrature points [N/m] and
  // at the end [N]; the steady tension at the root and the root tangent
  std::array<Vec3, kMaxQuadraturePoints> rest_point_loads_{};
  Vec3 rest_end_load_ = Vec3::Zero();
  double tension_root0_ = 0.0;
  Vec3 tangent_root0_ = Vec3::UnitX();
  // the steady aerodynamic loads per point (per unstretched length) [N/m] and on the basket
  std::array<Vec3, kMaxQuadraturePoints> rest_aero_point_{};
  DrogueAeroLoads rest_basket_;
  // RootTension's weights: t_0 - G at the points and the end, rho's basket rotation axis, and
  // K_el^T rho (n) (BuildTensionWeights)
  std::array<Vec3, kMaxQuadraturePoints> tension_weight_point_{};
  Vec3 tension_weight_end_ = Vec3::Zero();
  Vec3 tension_weight_moment_ = Vec3::Zero();
  CoordinateVector tension_weight_q_;
  std::array<Vec3, 3> e_end_{};  // frame at the coupling point
  Vec3 axis0_ = -Vec3::UnitX();  // basket trim axis
  std::array<Vec3, 2> e_rot_{};  // basket rotation axes
  Eigen::MatrixXd mass_, mass_inverse_, k_elastic_, k_aero_, stiffness_, damping_;
  Eigen::MatrixXd projection_inverse_;  // inverse of the translational block of M (n-2 x n-2)
  Eigen::MatrixXd strain_fit_;  // axial coordinates of a strain field at the points (n_t x n_quad)
  CoordinateVector q_el0_, q_aero0_;  // residuals at q = 0
  ModalLoadsInput steady_input_;
};

}  // namespace aar
