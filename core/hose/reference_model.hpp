#pragma once
/// \file
/// The nonlinear reference hose-basket model (DESIGN §4.10): a lumped-mass hose in frame A with
/// the basket rigid body pinned at its end, the yardstick of the modal model.
///
/// Discretisation. The hose of unstretched length L is cut into N segments of l_0 = L/N between
/// nodes x_0 = 0 (the root, fixed at A's origin) and x_N = x_0 (the coupling point); node i
/// carries m_i = \mu l_0 (\mu l_0 / 2 at the end). Segment j (nodes j-1, j), d_j = x_j -
/// x_{j-1}, t_j = d_j/|d_j|, carries the tension (extensible, Kelvin-Voigt internal damping c)
///   T_j = EA (\varepsilon_j + c \dot\varepsilon_j),  \varepsilon_j = |d_j|/l_0 - 1,
/// and the hose loads of seed eq. (1)(2) (HoseAeroLoad) by the trapezoidal rule: the half at
/// node k in {j-1, j} is f(v_k, t_j) |d_j|/2 for that node's exact relative velocity
/// v_k = u(m_j) - w_A x x_k - \dot x_k, with the air u sampled at the midpoint m_j. (A midpoint
/// rule, f(u(m_j) - w_A x m_j - \dot m_j) |d_j| halved, is as accurate, O(l_0^2), but cannot see
/// the node-to-node zig-zag, \dot x_k = (-1)^k w, whose midpoint velocity is zero: those grid
/// modes keep almost no damping (damping ratio 5e-5 at N = 40 against 0.03-0.1 for the smooth
/// modes), and energy passed to them by large motions stays there as a whip with kinks of a
/// radian between segments.) Bending: a discrete curvature spring at every interior node with
/// the energy E_i = (EI/l_0)(1 - t_i \cdot t_{i+1}) (= EI \kappa^2 l_0/2 for small angles, so it
/// converges to EI/2 \int \kappa^2 ds), and at the root for a clamped root condition against the
/// steady root tangent. Gravity \mu g and the apparent loads of the turning, accelerating frame A
/// (-m a of core/drogue/basket_body.hpp) act on every node.
///
/// Basket: the rigid body of the modal model (core/drogue/basket_body.hpp: the same eq. (3) loads
/// at the canopy, mass m at the CG e aft of x_0, inertia I_cg), with its forward axis x_D and an
/// angular velocity \omega normal to x_D relative to A (the modal model's two rotations; no spin,
/// which no load drives for an axisymmetric basket). Node N and the basket move together: with
/// d = -e x_D, I_0 = I_cg + m(|d|^2 1 - d d^T) and P = [e_1 e_2] two unit normals to x_D,
///   (m_N + m) \ddot x_0 - m [d]_x P \beta = F_N + F_b - m \omega x (\omega x d),
///   P^T m [d]_x \ddot x_0 + P^T I_0 P \beta = P^T (M_0 - \omega x I_0 \omega),  \dot\omega =
///   P\beta
/// (Newton–Euler about the moving pin; Greenwood, Advanced Dynamics, 2003, ch. 7), F_N the hose
/// forces on node N, F_b and M_0 the basket's aerodynamic, weight and apparent loads (force, and
/// moment about x_0). \dot x_D = \omega x x_D.
///
/// State y = (x_1, v_1, ..., x_N, v_N, x_D, \omega), 6N + 6 values. Node i's accelerations depend
/// on nodes i-2..i+2 and the basket's on nodes N-2..N, so the Jacobian is banded with upper half
/// bandwidth 11 and lower 23 (kReferenceUpperBandwidth, kReferenceLowerBandwidth).
///
/// Static equilibrium: Newton iteration on the 3N node positions and two basket rotations with
/// the accelerations as residual (dense Jacobian by central differences), from the continuous
/// steady state (core/hose/steady_state.hpp); its distance to the continuous state is the O(l_0^2)
/// error of the lumped discretisation.
///
/// Sources: the lumped-mass cable of M. A. Grosenbaugh, "Transient behavior of towed cable
/// systems during ship turning maneuvers", Ocean Engineering 34 (2007) 1532-1542, and of J. W.
/// Kamman and R. L. Huston, "Multibody dynamics modeling of variable length cable systems",
/// Multibody System Dynamics 5 (2001) 211-221; the discrete bending energy as in M. Bergou et al.,
/// "Discrete elastic rods", ACM Trans. Graphics 27 (2008) 63.
/// Valid range: any displacement with the hose in tension or slack (no buckling model: a slack
/// hose folds at the nodes), the basket axis not vertical. Time step: none (adaptive implicit
/// ARKODE, core/sim/reference_simulator.hpp); the axial wave speed sqrt(EA/\mu) ~ 500 m/s makes
/// the system stiff (highest axial frequency 2 sqrt(EA/(l_0 m_i)) ~ 1300 rad/s at N = 40).
/// Not real-time safe in its static solve; Derivative() is (noexcept, no allocation).
///
/// Variable length (a hose reel at the root; Kamman & Huston 2001). Hose is paid out and taken in
/// at the root, so the material coordinate from the coupling is conserved: nodes 1..N keep their
/// material and only the root segment (nodes 0, 1) changes. Its unstretched length l_r (SetRoot;
/// l_0 until set) replaces l_0 in that segment's strain, the aerodynamic arc length, the bending
/// springs at the root and at node 1 (at the mean length (l_r + l_0)/2 of the two segments) and
/// node 1's mass \mu (l_r + l_0)/2; with the reel's rate \dot L the root strain rate gains
/// -\dot L |d_1| / l_r^2 (unstretched hose moving through the exit), and paying out, node 1
/// accelerates the hose that joins it from rest at the exit (-\dot m_1 v_1, \dot m_1 = \mu \dot
/// L / 2; taken in, the hose leaves at node 1's velocity and exerts nothing). The unstretched
/// length is L = l_r + (N - 1) l_0. TakeInRootNode and PayOutRootNode change the node count
/// when l_r leaves [l_0/2, 3 l_0/2] (the caller's choice), with every remaining node's position and
/// velocity unchanged. With l_r = l_0 and \dot L = 0 every expression is the fixed-length one to
/// the bit.

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "core/common/frames.hpp"
#include "core/hose/basis.hpp"
#include "core/hose/steady_state.hpp"

namespace aar {

/// Largest number of reference segments (the flow field's point cap less the basket's point).
inline constexpr int kMaxReferenceSegments = 255;
/// Upper half bandwidth of the reference model's Jacobian [-].
inline constexpr int kReferenceUpperBandwidth = 11;
/// Lower half bandwidth of the reference model's Jacobian [-].
inline constexpr int kReferenceLowerBandwidth = 23;

/// Parameters of the reference model (validated, immutable).
struct ReferenceModelParams {
  SteadyStateParams steady;                     ///< hose, basket aerodynamics, air, gravity
  double bending_stiffness = 30.0;              ///< EI [N m^2]
  RootCondition root = RootCondition::kPinned;  ///< root condition of the bending springs
  Vec3 root_tangent_A = Vec3(-1.0, 0.0, 0.0);   ///< tangent a clamped root holds [-]
  Vec3 inertia_cg_D = Vec3(1.3, 1.0, 1.0);      ///< basket [Ixx, Iyy, Izz] about its CG [kg m^2]
  double canopy_offset = 0.6;                   ///< basket relative wind aft of x0 [m]
  int segments = 40;                            ///< N [-]
  double internal_damping = 1e-3;               ///< Kelvin-Voigt time c [s]
};

/// The air and the frame's motion as the hose sees them during one step.
struct ReferenceLoadsInput {
  /// Air velocity relative to A's translating origin, in A, at the segment midpoints [m/s].
  std::array<Vec3, kMaxReferenceSegments> air_A{};
  Vec3 air_basket_A = Vec3::Zero();      ///< the same at the coupling point [m/s]
  Vec3 a_origin_A = Vec3::Zero();        ///< acceleration of A's origin, in A [m/s^2]
  Vec3 w_A = Vec3::Zero();               ///< angular velocity of A, in A [rad/s]
  Vec3 dw_A = Vec3::Zero();              ///< its rate [rad/s^2]
  double density = 0.0;                  ///< air density [kg/m^3]
  Vec3 contact_force_A = Vec3::Zero();   ///< contact or coupling force on the basket at x0 [N]
  Vec3 contact_moment_A = Vec3::Zero();  ///< contact moment on the basket about x0 [N m]
};

/// Air velocity [m/s] at `count` points [m] (in A), written to `air_A`; false on failure.
using ReferenceAirSampler = std::function<bool(const Vec3* p_A, int count, Vec3* air_A)>;

/// The lumped-mass hose with the basket (see the file comment).
class ReferenceModel {
 public:
  /// Throws std::invalid_argument on a segment count outside [2, kMaxReferenceSegments].
  explicit ReferenceModel(const ReferenceModelParams& params);

  /// Segments N [-].
  [[nodiscard]] int segments() const noexcept { return n_; }
  /// Length of the state vector 6N + 6 [-].
  [[nodiscard]] int size() const noexcept { return 6 * n_ + 6; }
  /// Index [-] in the state vector of component k of node i (1-based; k 0..2 position, 3..5
  /// velocity); the basket's six states follow node N as "node N + 1" (0..2 axis, 3..5 angular
  /// velocity).
  [[nodiscard]] static constexpr std::size_t StateIndex(int i, int k) noexcept {
    return 6 * static_cast<std::size_t>(i - 1) + static_cast<std::size_t>(k);
  }
  /// Unstretched segment length l_0 [m].
  [[nodiscard]] double segment_length() const noexcept { return l0_; }
  /// Unstretched length of the root segment l_r [m].
  [[nodiscard]] double root_length() const noexcept { return root_length_; }
  /// The reel's rate \dot L the root strain rate and node 1's transport use, + paying out [m/s].
  [[nodiscard]] double root_rate() const noexcept { return root_rate_; }
  /// Unstretched hose length L = l_r + (N - 1) l_0 [m].
  [[nodiscard]] double length() const noexcept { return root_length_ + (n_ - 1) * l0_; }
  /// Sets the root segment's unstretched length [m] (> 0) and the reel's rate [m/s]. Real-time
  /// safe.
  void SetRoot(double root_length_m, double rate_mps) noexcept {
    root_length_ = root_length_m;
    root_rate_ = rate_mps;
  }
  /// Lumped mass of node i in 0..N [kg]: node 0, the root, holds half the root segment (it is
  /// fixed, so its mass enters no equation); the basket's mass is not included.
  [[nodiscard]] double NodeMass(int i) const noexcept;
  /// Taking in: removes node 1 from the state `y` (size() before, size() after), the root segment
  /// takes in the second one (l_r += l_0, N -= 1). Every other node, the basket and their
  /// velocities are unchanged. Returns false (nothing done) at N = 2. Not real-time safe.
  bool TakeInRootNode(std::vector<double>& y);
  /// Paying out: inserts a node on the root segment at l_0 from node 1 (l_r -= l_0, N += 1) into
  /// `y`, its position and velocity by linear interpolation along the segment from the root (at
  /// rest). Returns false (nothing done) at N = kMaxReferenceSegments or l_r <= l_0. Not real-time
  /// safe.
  bool PayOutRootNode(std::vector<double>& y);
  /// Parameters.
  [[nodiscard]] const ReferenceModelParams& params() const noexcept { return params_; }

  /// dy/dt for the state y (size()) under `in`, written to `y_dot`. Real-time safe.
  void Derivative(const double* y, const ReferenceLoadsInput& in, double* y_dot) const noexcept;

  /// Node i in 0..N (0: the root at the origin) [m].
  [[nodiscard]] Vec3 Node(const double* y, int i) const noexcept;
  /// Velocity of node i relative to A [m/s].
  [[nodiscard]] Vec3 NodeVelocity(const double* y, int i) const noexcept;
  /// Basket forward axis (unit) [-].
  [[nodiscard]] Vec3 Axis(const double* y) const noexcept;
  /// Basket angular velocity relative to A, normal to its axis, in A [rad/s].
  [[nodiscard]] Vec3 AngularVelocity(const double* y) const noexcept;
  /// The N segment midpoints then the coupling point (N + 1 points) [m]: where the air is needed.
  void AirPoints(const double* y, Vec3* points_A) const noexcept;
  /// Tension at the root [N], extrapolated from the first two segments. Real-time safe.
  [[nodiscard]] double RootTension(const double* y) const noexcept;
  /// The root tension's fall per unit reel rate, -\partial T_root / \partial \dot L [N s/m]:
  /// the Kelvin-Voigt part of the root segment's strain rate. Real-time safe.
  [[nodiscard]] double RootTensionPerReelRate(const double* y) const noexcept;
  /// The least segment tension [N] (EA times strain and its Kelvin-Voigt rate). Real-time
  /// safe.
  [[nodiscard]] double LeastTension(const double* y) const noexcept;
  /// Position at unstretched arc length s from the root [m] (linear between nodes) [m].
  [[nodiscard]] Vec3 PointAt(const double* y, double s) const noexcept;

  /// The nodes on the continuous steady shape `steady`, at rest, the basket at its trim (size()).
  [[nodiscard]] std::vector<double> StateOnSteadyShape(const SteadyStateResult& steady) const;

  /// Static equilibrium from `y` (at rest) in the air `air` (sampled again every iteration) and
  /// the frame motion of `in` (its air fields are overwritten). Returns the largest acceleration
  /// left [m/s^2, rad/s^2]; `y` holds the solution. Not real-time safe.
  double SolveStatic(const ReferenceAirSampler& air, ReferenceLoadsInput in, std::vector<double>& y,
                     int max_iterations = 30) const;

 private:
  // tension of segment j in 1..N [N]
  [[nodiscard]] double SegmentTension(const double* y, int j) const noexcept;

  // unstretched length of segment j in 1..N [m]
  [[nodiscard]] double SegmentLength(int j) const noexcept { return j == 1 ? root_length_ : l0_; }

  ReferenceModelParams params_;
  int n_ = 0;
  double l0_ = 0.0;
  double root_length_ = 0.0;  // l_r [m]
  double root_rate_ = 0.0;    // \dot L [m/s]
};

}  // namespace aar
