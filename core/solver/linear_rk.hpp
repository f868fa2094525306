#pragma once
/// \file
/// Fixed-step Runge-Kutta integration of
///   \dot y = A y + g(t, y),
/// A constant (between re-linearisations), with the implicit stages reduced to products with
/// precomputed dense operators: the same method as ImexIntegrator
/// (core/solver/imex_integrator.hpp), defined by the same ARKODE Butcher tables loaded by name,
/// without ARKODE's per-step machinery.
///
/// Stages (an ARK pair: A^I, b^I, c^I implicit, A^E, b^E, c^E explicit; h the step):
///   s_i = y_n + h \sum_{j<i} (a^E_{ij} g_j + a^I_{ij} A z_j),
///   (I - h a^I_{ii} A) z_i = s_i,   g_i = g(t_n + c^E_i h, z_i),
///   y_{n+1} = y_n + h \sum_i (b^E_i g_i + b^I_i A z_i).
/// The solve is a product with the precomputed inverse N_i = (I - h a^I_{ii} A)^{-1} (one per
/// distinct diagonal value; an SDIRK or ESDIRK table has one), and A z_i = (z_i - s_i)/(h a^I_{ii})
/// follows from the stage equation without a product. An explicit stage (a^I_{ii} = 0) costs one
/// product A z_i. A DIRK alone ("ARKODE_ERK_NONE") puts g into the implicit part and resolves its
/// dependence on y as ARKODE does for a problem declared linear: one Newton iteration with the
/// Jacobian A from the predictor y_n, i.e.
///   z_i = N_i (s_i + h a^I_{ii} g(t_i, y_n)),   F_i = A z_i + g(t_i, z_i),
/// with s_i = y_n + h \sum_{j<i} a^I_{ij} F_j, t_i = t_n + c^I_i h (two evaluations of g per
/// implicit stage, as ARKODE's predictor-corrector form takes them).
///
/// With g held at its value g_n = g(t_n, y_n) over the step the whole step is linear in (y_n, g_n):
///   y_{n+1} = R(hA) y_n + h S(hA) g_n,
/// R the stability function of the implicit table and S its response to a constant forcing, both
/// dense n x n matrices precomputed by running the stage recursion above on matrices. That is a
/// different method (first order in the dependence of g on y and t; exact to the table's order
/// for a constant g) that costs one product with R and one with S per step; HeldRemainderMaps
/// folds a part of g that is linear in y into R.
///
/// Sources: Kennedy & Carpenter, Appl. Numer. Math. 44 (2003) 139-181 (ARK methods);
/// Hairer & Wanner, Solving ODEs II (1996), §IV.3 (stability function of a Runge-Kutta method);
/// the ARKODE 6.4 ARKStep stage algorithm (arkStep_TakeStep_Z) for the stage arithmetic.
/// Time-step limit: none from the implicit part (A-stable tables); the explicit part as for
/// ImexIntegrator. Building is not real-time safe; the steps are (noexcept, no allocation).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/solver/imex_integrator.hpp"

namespace aar {

/// Largest number of stages of the ARKODE 6.4 tables (ARK548L2SA: 8) [-].
inline constexpr int kMaxRkStages = 8;

/// An s x s Butcher matrix [-].
using ButcherMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRkStages, kMaxRkStages>;
/// A vector over the stages (s) [-].
using ButcherVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRkStages, 1>;

/// The Butcher tables of a method: an ARK pair, or a DIRK alone (explicit part empty).
struct RkTables {
  int stages = 0;            ///< s [-]
  int order = 0;             ///< order of the pair (the smaller of the two), or of the DIRK [-]
  bool imex = false;         ///< an explicit table is present (g is explicit)
  ButcherMatrix a_implicit;  ///< A^I (s x s, lower triangular) [-]
  ButcherVector b_implicit;  ///< b^I (s) [-]
  ButcherVector c_implicit;  ///< c^I (s) [-]
  ButcherMatrix a_explicit;  ///< A^E (s x s, strictly lower triangular; empty without imex) [-]
  ButcherVector b_explicit;  ///< b^E (s) [-]
  ButcherVector c_explicit;  ///< c^E (s) [-]
};

/// The tables of `implicit_table` and `explicit_table` (names as ImexParams, checked by
/// CheckTableNames) from ARKODE (ARKodeButcherTable_LoadDIRKByName, _LoadERKByName). Throws
/// std::invalid_argument for names that cannot be used together. Not real-time safe.
RkTables LoadRkTables(const std::string& implicit_table, const std::string& explicit_table);

/// The precomputed operators of one linearisation and step: immutable once built, so that any
/// number of workspaces may step with one of them from different threads.
class LinearRkOperators {
 public:
  /// For the n x n matrix `a`, the step and tables of `params`. Throws std::invalid_argument for
  /// a bad size, step or table, std::runtime_error when a stage matrix I - h a_ii A is singular.
  /// Not real-time safe (O(s n^3)).
  LinearRkOperators(const Eigen::MatrixXd& a, const ImexParams& params);

  /// Number of states n [-].
  [[nodiscard]] int size() const noexcept { return n_; }
  /// Fixed step h [s].
  [[nodiscard]] double dt() const noexcept { return dt_; }
  /// Order of the method (LinearRkStep) [-].
  [[nodiscard]] int order() const noexcept { return tables_.order; }
  /// The tables.
  [[nodiscard]] const RkTables& tables() const noexcept { return tables_; }
  /// A (n x n) [1/s].
  [[nodiscard]] const Eigen::MatrixXd& matrix() const noexcept { return a_; }
  /// N_i = (I - h a^I_ii A)^{-1} of an implicit stage i (n x n) [-].
  [[nodiscard]] const Eigen::MatrixXd& stage_inverse(int stage) const noexcept {
    return inverses_[static_cast<std::size_t>(inverse_of_stage_[static_cast<std::size_t>(stage)])];
  }
  /// R(hA): the step's map of y_n when g = 0 (n x n) [-].
  [[nodiscard]] const Eigen::MatrixXd& propagator() const noexcept { return propagator_; }
  /// S(hA): y_{n+1} = R y_n + h S g for a g constant over the step (n x n) [-].
  [[nodiscard]] const Eigen::MatrixXd& forcing_response() const noexcept { return forcing_; }

 private:
  int n_ = 0;
  double dt_ = 0.0;
  RkTables tables_;
  Eigen::MatrixXd a_;                                 // A (n x n)
  std::vector<Eigen::MatrixXd> inverses_;             // N for each distinct diagonal (n x n)
  std::array<int, kMaxRkStages> inverse_of_stage_{};  // index into inverses_ (-1: explicit)
  Eigen::MatrixXd propagator_;                        // R(hA) (n x n)
  Eigen::MatrixXd forcing_;                           // S(hA) (n x n)
};

/// Scratch of LinearRkStep (every stage vector), sized at construction for one operator set.
struct LinearRkWorkspace {
  /// Sized for `ops`. Not real-time safe.
  explicit LinearRkWorkspace(const LinearRkOperators& ops);
  Eigen::MatrixXd implicit_rates;  ///< A z_i, or F_i of a DIRK alone (n x s) [unit of y / s]
  Eigen::MatrixXd explicit_rates;  ///< g_i (n x s; n x 0 without imex) [unit of y / s]
  Eigen::VectorXd stage;           ///< z_i (n) [unit of y]
  Eigen::VectorXd sum;             ///< s_i (n) [unit of y]
  Eigen::VectorXd predicted;       ///< g(t_i, y_n) of a DIRK alone (n) [unit of y / s]
  Eigen::VectorXd start;           ///< y_n (n) [unit of y]
};

/// One step of the method of the tables from t: y (length ops.size()) <- y_{n+1}; `rhs` may be
/// null (g = 0). Returns kNonFinite (y unchanged) when the new state is not finite. Real-time
/// safe.
IntegratorStatus LinearRkStep(const LinearRkOperators& ops, LinearRkWorkspace& workspace, double t,
                              double* y, ExplicitRhs rhs, void* user) noexcept;

/// The step of \dot y = A y + E (F y + u) with u held at its value at the step's start, collapsed:
///   y_{n+1} = \Phi y_n + \Gamma u,  \Phi = R + h S E F,  \Gamma = h S E,
/// R, S of LinearRkOperators. E (n x m) says where the held input acts, F (m x n) the part of it
/// that is linear in y (may be empty: m x 0 means none). Immutable once built.
class HeldRemainderMaps {
 public:
  /// From `ops`, E = `input` (n x m) and F = `feedback` (m x n, or 0 x 0 for none). Throws
  /// std::invalid_argument on a size mismatch. Not real-time safe.
  HeldRemainderMaps(const LinearRkOperators& ops, const Eigen::MatrixXd& input,
                    const Eigen::MatrixXd& feedback);

  /// Number of states n [-].
  [[nodiscard]] int size() const noexcept { return static_cast<int>(phi_.rows()); }
  /// Number of inputs m [-].
  [[nodiscard]] int inputs() const noexcept { return static_cast<int>(gamma_.cols()); }
  /// \Phi (n x n) [-].
  [[nodiscard]] const Eigen::MatrixXd& phi() const noexcept { return phi_; }
  /// \Gamma (n x m) [s].
  [[nodiscard]] const Eigen::MatrixXd& gamma() const noexcept { return gamma_; }

 private:
  Eigen::MatrixXd phi_;    // (n x n)
  Eigen::MatrixXd gamma_;  // (n x m)
};

/// y <- \Phi y + \Gamma u (u of length maps.inputs()); `scratch` has length maps.size(). Returns
/// kNonFinite (y unchanged) when the new state is not finite. Real-time safe.
IntegratorStatus HeldRemainderStep(const HeldRemainderMaps& maps, const double* u, double* y,
                                   double* scratch) noexcept;

}  // namespace aar
