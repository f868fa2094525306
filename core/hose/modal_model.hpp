#pragma once
/// \file
/// The modal hose-basket model of seed §2.4 (eq. (5)–(10)), linearised about the steady state.
///
/// Kinematics. With s the unstretched arc length, u = s/L, the steady shape r_0(s) in frame A and
/// its parallel-transport (Bishop) frame e_t = t_0, e_n, e_b = t_0 x e_n (e_n starts in the
/// vertical plane of the root tangent and is carried along without twist), the hose is
///   r(s, t) = r_0(s) + \sum_{d \in \{t,n,b\}} \sum_k c_{d,k}(t) B_{d,k}(u) e_d(s)     (seed (6))
/// with B_{t,k} the axial and B_{n,k} = B_{b,k} the bending functions of seed (7)
/// (core/hose/basis.hpp; or the normal modes of the tensioned hose), and the basket, pinned at
/// the coupling point x_0 = r(L), turned from its trim attitude by a small rotation
/// \theta = \theta_1 e_1 + \theta_2 e_2 about two axes normal to its trim axis. The coordinates
/// are q = (c_t, c_n, c_b, \theta_1, \theta_2).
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
/// Sources: seed §2.4; the weak form and Rayleigh–Ritz as in Meirovitch, Principles and
/// Techniques of Vibrations (1997); the towed-cable linearisation as in Ablow & Schechter (1983).
/// Valid range: displacements small against the hose length (|c| up to a few metres), the basket
/// within ~20 deg of trim, the hose in tension. Building is not real-time safe; the force
/// evaluations are (noexcept, no allocation).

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
  /// Tension at the root [N] for q. Real-time safe.
  [[nodiscard]] double RootTension(const double* q) const noexcept;

  /// Nonlinear elastic and gravity generalised forces (n) [N, N m]. Real-time safe.
  void ElasticForces(const ModalShape& shape, double* q_out) const noexcept;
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
  /// across that axis. A different length: the hose coefficients are carried over unchanged in
  /// u = s/L (a physical projection would force the strain Delta L / L into the hose), the basket
  /// as above. `scratch` is overwritten. Real-time safe (no allocation).
  void AdoptCoordinates(const ModalModel& previous, const double* q_prev, const double* v_prev,
                        double* q_out, double* v_out, ModalShape& scratch) const noexcept;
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
  std::array<Vec3, 3> e_end_{};       // frame at the coupling point
  Vec3 axis0_ = -Vec3::UnitX();       // basket trim axis
  std::array<Vec3, 2> e_rot_{};       // basket rotation axes
  Eigen::MatrixXd mass_, mass_inverse_, k_elastic_, k_aero_, stiffness_, damping_;
  Eigen::MatrixXd projection_inverse_;  // inverse of the translational block of M (n-2 x n-2)
  CoordinateVector q_el0_, q_aero0_;    // residuals at q = 0
  ModalLoadsInput steady_input_;
};

}  // namespace aar
