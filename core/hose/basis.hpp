#pragma once
/// \file
/// Basis functions of the modal hose model, seed eq. (6)–(7), in u = s/L \in [0, 1].
///
/// Axial (string operator, seed eq. (7) first line): B'' = -\beta^2 B, B(0) = 0, B'(1) = 0, so
///   B_k(u) = \sqrt{2} \sin \beta_k u,  \beta_k = (k - 1/2)\pi,  k = 1, 2, ...
/// Bending (beam operator, seed eq. (7) second and third line): B'''' = \beta^4 B with a free end
/// B''(1) = B'''(1) = 0 and the root from config (Meirovitch, Principles and Techniques of
/// Vibrations, 1997, bending of beams; Blevins, Formulas for Natural Frequency and Mode Shape,
/// 1979, Table 8-1):
///  - clamped, B(0) = B'(0) = 0: \cos\beta\cosh\beta = -1, \beta_k \to (k - 1/2)\pi,
///    B_k = \cosh\beta u - \cos\beta u - \sigma_k(\sinh\beta u - \sin\beta u),
///    \sigma_k = (\cosh\beta + \cos\beta)/(\sinh\beta + \sin\beta);
///  - pinned, B(0) = B''(0) = 0: \tan\beta = \tanh\beta, \beta_k \to (k + 1/4)\pi,
///    B_k = c_k(\sin\beta u + \gamma_k \sinh\beta u), \gamma_k = \sin\beta/\sinh\beta,
///    c_k = \sqrt{2/(1 - \gamma_k^2)} (closed-form norm, using the characteristic equation).
///    The pinned–free operator also has the eigenvalue \beta = 0 with the rigid rotation about the
///    pin, B_0 = \sqrt{3} u. It is kept as the first function of the pinned basis: it is the
///    pendulum motion of a hose hanging from a pin, which the elastic functions (all orthogonal to
///    u) cannot represent. The pinned basis of n functions is B_0 and the first n - 1 elastic ones.
/// Every function is orthonormal on [0, 1]: \int_0^1 B_j B_k du = \delta_{jk}.
///
/// Numerical stability: \cosh\beta u - \sigma\sinh\beta u cancels catastrophically for large
/// \beta (it is O(1) while each term is O(e^\beta)). It is evaluated as
///   \tfrac12(1 + \sigma) e^{-\beta u} + a\, e^{-\beta(1 - u)},
///   a = \tfrac12(1 - \sigma)e^{\beta} = (\sin\beta - \cos\beta - e^{-\beta})/
///       (1 - e^{-2\beta} + 2 e^{-\beta}\sin\beta),
/// and \gamma\sinh\beta u = \sin\beta (e^{-\beta(1-u)} - e^{-\beta(1+u)})/(1 - e^{-2\beta}); all
/// terms are bounded by O(1), so B_k^{(n)} is accurate to O(\beta^{n+1} \epsilon) for every
/// k <= kMaxModesPerDirection. Characteristic roots are found to machine precision by safeguarded
/// Newton iteration inside a sign-change bracket around the asymptotic root.
///
/// Normal-mode basis (the second selectable basis): orthonormal combinations
/// \Psi_k = \sum_a C_{ak} \psi_a of an inner polynomial set \psi_a (x = 2u - 1, P_m Legendre)
/// that satisfies the root condition:
///  - pinned, \psi(0) = 0: \psi_0 = u, \psi_a = (P_{a+1} - P_{a-1})/\nu_a, a >= 1;
///  - clamped, \psi(0) = \psi'(0) = 0: \psi_0 = u^2, \psi_1 = u^3,
///    \psi_a = (P_m - \tfrac{2(2m+5)}{2m+7} P_{m+2} + \tfrac{2m+3}{2m+7} P_{m+4})/\nu_a, m = a - 2
///    (J. Shen, SIAM J. Sci. Comput. 15 (1994) 1489, doi:10.1137/0915089);
/// \nu_a their L2 norms on [0, 1]; the free end is natural. The coefficients C come from the
/// normal modes of a fine discretisation (core/hose/normal_mode_basis.hpp).
///
/// Construction is a start-up operation (it throws std::invalid_argument); evaluation and
/// sampling into preallocated storage are real-time safe.

#include <Eigen/Core>

#include "core/common/quadrature.hpp"
namespace aar {

/// Largest number of basis functions per direction (compile-time cap of every modal array).
inline constexpr int kMaxModesPerDirection = 32;

/// Boundary condition of the hose at its root (the reel/exit of the pod).
enum class RootCondition {
  kClamped,  ///< displacement and slope fixed
  kPinned,   ///< displacement fixed, free to rotate
};

/// A column of one value per basis function (n <= kMaxModesPerDirection).
using ModalVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxModesPerDirection, 1>;
/// A square matrix over the basis functions of one direction (n x n, n <= kMaxModesPerDirection).
using ModalMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxModesPerDirection,
                                  kMaxModesPerDirection>;
/// Values at sample points (rows) of each basis function (columns), capped at
/// kMaxQuadraturePoints x kMaxModesPerDirection.
using SampleMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxQuadraturePoints,
                                   kMaxModesPerDirection>;

/// Which eigenproblem of seed eq. (7) the functions solve.
enum class BasisFamily {
  kAxialFixedFree,      ///< string: B'' = -beta^2 B, B(0) = 0, B'(1) = 0
  kBendingClampedFree,  ///< beam: B'''' = beta^4 B, B(0) = B'(0) = 0, B''(1) = B'''(1) = 0
  kBendingPinnedFree,   ///< beam: B'''' = beta^4 B, B(0) = B''(0) = 0, B''(1) = B'''(1) = 0
  kNormalModes,         ///< orthonormalised normal modes of a discretised hose operator
};

/// Largest size of the inner polynomial set of the normal-mode basis (polynomial degree <= 98:
/// products integrate exactly with kMaxQuadraturePoints Gauss–Legendre points).
inline constexpr int kMaxInnerFunctions = 96;
/// Coefficients of basis functions (columns) on the inner polynomial set (rows).
using InnerCoefficients = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
                                        kMaxInnerFunctions, kMaxModesPerDirection>;
/// The inner polynomial functions and their u-derivatives at one point.
struct InnerValues {
  double b[kMaxInnerFunctions];   ///< psi_a(u) [-]
  double d1[kMaxInnerFunctions];  ///< psi_a'(u) [-]
  double d2[kMaxInnerFunctions];  ///< psi_a''(u) [-]
  double d3[kMaxInnerFunctions];  ///< psi_a'''(u) [-]
};
/// The first `count` <= kMaxInnerFunctions inner polynomial functions (see the file comment) for
/// the given root condition at u in [0, 1]. Real-time safe.
void EvaluateInnerPolynomials(RootCondition root, int count, double u, InnerValues& out) noexcept;

/// A basis function and its first three derivatives with respect to u at one point.
struct BasisValue {
  double b = 0.0;   ///< B(u) [-]
  double d1 = 0.0;  ///< dB/du [-]
  double d2 = 0.0;  ///< d^2B/du^2 [-]
  double d3 = 0.0;  ///< d^3B/du^3 [-]
};

/// Basis functions and derivatives sampled at a set of points u_i (rows i, columns k).
struct BasisSamples {
  QuadratureVector u;  ///< sample points (n_points) [-]
  SampleMatrix b;      ///< B_k(u_i) (n_points x n_functions) [-]
  SampleMatrix d1;     ///< B_k'(u_i) [-]
  SampleMatrix d2;     ///< B_k''(u_i) [-]
  SampleMatrix d3;     ///< B_k'''(u_i) [-]
};

/// An orthonormal set of basis functions on u \in [0, 1] (see the file comment for the equations).
/// A value type: copyable, no heap storage.
class Basis {
 public:
  /// n axial (string) functions, 1 <= n <= kMaxModesPerDirection. Throws std::invalid_argument.
  static Basis AxialFixedFree(int n);
  /// n bending (beam) functions with the given root condition and a free end,
  /// 1 <= n <= kMaxModesPerDirection. Throws std::invalid_argument.
  static Basis Bending(RootCondition root, int n);
  /// Functions Psi_k = sum_a coefficients(a, k) psi_a on the inner polynomial set of `root`
  /// (columns: functions, at most kMaxModesPerDirection; rows: inner functions), with the
  /// eigenvalues omega_k^2 [rad^2/s^2] of the operator they are modes of. The caller guarantees
  /// orthonormality (core/hose/normal_mode_basis.hpp). Throws std::invalid_argument on bad sizes.
  static Basis NormalModes(RootCondition root, const InnerCoefficients& coefficients,
                           const ModalVector& eigenvalues);

  /// Which eigenproblem the functions solve.
  BasisFamily family() const noexcept { return family_; }
  /// Number of functions n [-].
  int size() const noexcept { return static_cast<int>(beta_.size()); }
  /// Root condition the functions satisfy (clamped for the axial family: B(0) = 0 only).
  RootCondition root() const noexcept { return root_; }
  /// Wave number beta_k of function k (0-based) in u [-]; 0 for the pinned rigid rotation and for
  /// the normal-mode family.
  double beta(int k) const noexcept { return beta_[k]; }
  /// Eigenvalue of function k: beta^2 for the string (-B'' = beta^2 B), beta^4 for the beam
  /// (B'''' = beta^4 B) [-]; omega_k^2 of the operator for the normal-mode family [rad^2/s^2].
  double Eigenvalue(int k) const noexcept;

  /// Function k (0-based) and its first three u-derivatives at u in [0, 1]. Real-time safe.
  BasisValue Evaluate(int k, double u) const noexcept;
  /// Every function and derivative at the points u (at most kMaxQuadraturePoints; at the
  /// quadrature nodes for the Galerkin projection, on a uniform grid for the IG description).
  /// Real-time safe when `out` already has its final size.
  void Sample(const QuadratureVector& u, BasisSamples& out) const noexcept;
  /// As Sample(u, out), returning a new value. Not real-time safe (resizes).
  BasisSamples Sample(const QuadratureVector& u) const;

 private:
  Basis() = default;

  // B_k(u) = scale_k [cos_k cos(beta u) + sin_k sin(beta u) + left_k e^{-beta u}
  //                   + right_k e^{-beta (1 - u)}], except the rigid rotation sqrt(3) u
  BasisFamily family_ = BasisFamily::kAxialFixedFree;
  RootCondition root_ = RootCondition::kClamped;
  ModalVector beta_;   // wave numbers (n) [-]
  ModalVector scale_;  // normalisation (n) [-]
  ModalVector cos_;    // coefficient of cos(beta u) (n) [-]
  ModalVector sin_;    // coefficient of sin(beta u) (n) [-]
  ModalVector left_;   // coefficient of exp(-beta u) (n) [-]
  ModalVector right_;  // coefficient of exp(-beta (1 - u)) (n) [-]
  // normal-mode family only: eigenvalues omega^2 (n) [rad^2/s^2], inner coefficients
  // (n_inner x n) [-]
  ModalVector eigenvalue_;
  InnerCoefficients inner_;
};

/// Root k >= 1 of cos(beta) cosh(beta) = -1 (clamped–free beam), to machine precision [-].
/// Not real-time safe (throws std::invalid_argument for k < 1).
double ClampedFreeRoot(int k);
/// Root k >= 1 of tan(beta) = tanh(beta) (pinned–free beam, elastic modes) [-].
/// Not real-time safe (throws std::invalid_argument for k < 1).
double PinnedFreeRoot(int k);

/// n uniformly spaced points u_i = i/(n - 1), i = 0..n-1, 2 <= n <= kMaxQuadraturePoints (the IG
/// description's grid). Throws std::invalid_argument. Not real-time safe.
QuadratureVector UniformGrid(int n);

}  // namespace aar
