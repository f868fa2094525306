#pragma once
/// \file
/// The explicit remainder of the modal model (core/hose/modal_model.hpp) evaluated in one pass
/// over the quadrature points: the same kinematics, loads and projections as ModalModel::Shape,
/// AeroForces and FrameAndContactForces (the same formulas, the same shared load functions
/// HoseAeroLoad, BasketCanopyAero and FrameAcceleration), with the steady data stored per
/// Cartesian component (one array over the points each) so that the sums over the points run as
/// vector operations, and the hose's aerodynamic and inertial loads projected together:
///   Q_j = \sum_d \sum_i w_i B_{d,j}(u_i) e_{d,i} . (f_a(v_rel,i, r'_i) - \mu a_i)
///         + b_{d,j}(1) e_d(L) . (F_basket,a + F_basket,i) + rotations,
/// with v_rel,i = v_i - w x r_i - \dot r_i and a_i the apparent acceleration of the moving frame
/// (core/drogue/basket_body.hpp); with the inextensional companions U_{d,k} e_t of the transverse
/// functions in the kinematics and in the test functions as the model has them. Remainder R of the
/// model (its file comment):
///   R = Q_a(q, \dot q; v) - Q_a(0, 0; v_0) [+ K_a q + C \dot q] [+ Q_inertial + Q_contact].
/// Valid range and sources as the model's. Building is not real-time safe; the evaluations are
/// (noexcept, no allocation).

#include <array>

#include "core/hose/modal_model.hpp"

namespace aar {

/// The hose and basket at the quadrature points for one (q, q dot), per component in A.
struct ModalRemainderWorkspace {
  std::array<PointVector, 3> r;      ///< position x, y, z (n_quad) [m]
  std::array<PointVector, 3> dr_ds;  ///< r' (n_quad) [-]
  std::array<PointVector, 3> r_dot;  ///< velocity relative to A (n_quad) [m/s]
  std::array<PointVector, 3> load;   ///< hose load per unstretched length (n_quad) [N/m]
  /// The points' displacements, slopes' changes or velocities, x y z blocks (3 n_quad).
  using StackedVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3 * kMaxQuadraturePoints, 1>;
  StackedVector displacement;  ///< r - r_0 [m]
  StackedVector slope;         ///< r' - r_0' [-]
  StackedVector velocity;      ///< r dot [m/s]
  /// The same products in float (ModalRemainder built with single precision).
  using StackedVectorF = Eigen::Matrix<float, Eigen::Dynamic, 1, 0, 6 * kMaxQuadraturePoints, 1>;
  /// A translation coordinate vector in float (n - 2).
  using CoordinateVectorF = Eigen::Matrix<float, Eigen::Dynamic, 1, 0, kMaxModalCoordinates, 1>;
  StackedVectorF motion_f;      ///< r - r_0, then r' - r_0' (6 n_quad) [m, -]
  StackedVectorF velocity_f;    ///< r dot (3 n_quad) [m/s]
  CoordinateVectorF q_f;        ///< q of the translations (n - 2) [m]
  CoordinateVectorF q_dot_f;    ///< q dot of the translations (n - 2) [m/s]
  PointVector projected;        ///< w_i e_d . load of one direction (n_quad) [N]
  Vec3 x0 = Vec3::Zero();       ///< coupling point [m]
  Vec3 x0_dot = Vec3::Zero();   ///< its velocity relative to A [m/s]
  Vec3 axis_D = Vec3::UnitX();  ///< basket forward axis [-]
  Vec3 omega_D = Vec3::Zero();  ///< basket angular velocity relative to A, in A [rad/s]
};

/// The remainder evaluator of one ModalModel (which it copies what it needs from; immutable).
class ModalRemainder {
 public:
  /// From `model`; with `single_precision` Kinematics() forms the points' displacements, slopes'
  /// changes and velocities in float (each rounded to about 6e-8 of the largest term of its sum:
  /// 1e-7 m for the default hose's displacements of about 1 m) and adds them to the steady
  /// values in double. Not real-time safe.
  explicit ModalRemainder(const ModalModel& model, bool single_precision = false);

  /// Number of generalised coordinates n [-].
  [[nodiscard]] int size() const noexcept { return n_; }
  /// Number of quadrature points [-].
  [[nodiscard]] int points() const noexcept { return n_quad_; }
  /// Whether Kinematics() forms its products in float.
  [[nodiscard]] bool single_precision() const noexcept { return single_; }

  /// Kinematics of (q, q dot) (n each) into `ws` (ModalModel::Shape without bending): the
  /// points' positions, slopes and velocities are linear in q and q dot, so each is one product
  /// with a precomputed (3 n_quad x n - 2) map (the rotation coordinates move no point).
  /// Real-time safe.
  void Kinematics(const double* q, const double* q_dot, ModalRemainderWorkspace& ws) const noexcept;

  /// Positions alone: ws.r and ws.x0 of q as Kinematics() gives them. Real-time safe.
  void Positions(const double* q, ModalRemainderWorkspace& ws) const noexcept;

  /// The basket alone: ws.x0, x0_dot, axis_D, omega_D of (q, q dot) as Kinematics() gives them.
  /// Real-time safe.
  void Coupling(const double* q, const double* q_dot, ModalRemainderWorkspace& ws) const noexcept;

  /// Position in A of quadrature point i after Kinematics() [m].
  [[nodiscard]] static Vec3 Point(const ModalRemainderWorkspace& ws, int i) noexcept {
    return Vec3(ws.r[0](i), ws.r[1](i), ws.r[2](i));
  }

  /// Q_a(q, q dot; in.air) - Q_a(0, 0; v_0) for the kinematics in `ws`, plus with `frame` the
  /// loads of the moving frame and of contact (FrameAndContactForces from `in`), into `out` (n)
  /// [N, N m]; `ws.load` is overwritten. in.frame_forces is not read. Real-time safe.
  void Forces(ModalRemainderWorkspace& ws, const ModalLoadsInput& in, bool frame,
              double* out) const noexcept;

  /// out += K_a q + C q dot: the linear part of the aerodynamic forces that the model's
  /// implicit part holds (n) [N, N m]. Real-time safe.
  void AddLinearPart(const double* q, const double* q_dot, double* out) const noexcept;

 private:
  int n_ = 0;
  int n_quad_ = 0;
  std::array<int, 3> n_dir_{};
  std::array<int, 3> offset_{};
  SteadyStateParams steady_params_;
  double canopy_offset_ = 0.0;
  Vec3 p_drogue_A_ = Vec3::Zero();
  // per point (n_quad): arc length, weight, steady position and r' (per component)
  PointVector s_, w_ds_;
  std::array<PointVector, 3> r0_, dr0_;
  // per direction d and component c: e_d and its derivative along s at the points (n_quad)
  std::array<std::array<PointVector, 3>, 3> e_, de_;
  std::array<SampleMatrix, 3> b_, db_;  // B, B'/L per direction (n_quad x n_d)
  std::array<ModalVector, 3> b_end_;    // B(1) per direction (n_d)
  std::array<Vec3, 3> e_end_{};         // frame at the coupling point
  // the transverse functions' inextensional companions (d = 1, 2; entry 0 unused): U_{d,k} at
  // the points (n_quad x n_d), kappa . e_d there (n_quad), U_{d,k}(L) (n_d)
  bool companions_ = false;
  std::array<SampleMatrix, 3> cu_;
  std::array<PointVector, 3> kappa_d_;
  std::array<ModalVector, 3> cu_end_;
  // the points' displacement and slope per translation coordinate, x y z blocks
  // (3 n_quad x n - 2): Kinematics() as products
  Eigen::MatrixXd position_map_, slope_map_;
  Vec3 axis0_ = -Vec3::UnitX();       // basket trim axis
  std::array<Vec3, 2> e_rot_{};       // basket rotation axes
  CoordinateVector q_aero0_;          // Q_a(0, 0; v_0) (n)
  Eigen::MatrixXd k_aero_, damping_;  // K_a, C (n x n)
  // single precision: [position_map_; slope_map_] in float (6 n_quad x n - 2)
  bool single_ = false;
  Eigen::MatrixXf motion_map_f_;
};

}  // namespace aar
