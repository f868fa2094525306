#pragma once
/// \file
/// Fixed-step implicit-explicit Runge-Kutta integration with SUNDIALS ARKODE (ARKStep) of
///   \dot y = A y + g(t, y),
/// with A constant (the stiff linear part: the linearised hose-basket system, integrated
/// implicitly) and g the nonlinear remainder (flow-field and contact forces, explicit). This is
/// the seed paper's "implicit Runge-Kutta method, which is unconditionally stable" (§2.4).
///
/// Tables are chosen by ARKODE name: an IMEX pair such as ARKODE_ARK324L2SA_DIRK_4_2_3 with
/// ARKODE_ARK324L2SA_ERK_4_2_3 (order 3, L-stable implicit part), or a DIRK alone
/// (ARKODE_SDIRK_2_1_2, ..., with "ARKODE_ERK_NONE") in which case g joins the implicit part and
/// its dependence on y is resolved by one Newton iteration with the Jacobian A (linearly implicit).
/// The problem is declared linear (one Newton iteration) and solved by a matrix-embedded linear
/// solver that holds A and the LU factors of (I - gamma A): the factors are computed again only
/// when gamma = h a_ii changes, which with a fixed step and an SDIRK/ESDIRK table happens once, at
/// the first step, which the constructor takes and discards so that no factorisation happens in
/// real time.
///
/// Time-step limit: none from the implicit part (L-stable tables); the explicit part needs
/// dt below the stability limit of the ERK table for the spectrum of dg/dy (small for
/// aerodynamic forcing). Step() is real-time safe: no allocation, no exception, no output.

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/LU>

namespace aar {

/// Outcome of one step.
enum class IntegratorStatus {
  kOk,             ///< step taken
  kSolverFailure,  ///< ARKODE reported an error; y is unchanged
  kNonFinite,      ///< the new state has a NaN or infinity; y is unchanged
};

/// Explicit right-hand side g(t, y) -> g, each of length n. Must be noexcept and allocation-free.
using ExplicitRhs = void (*)(double t, const double* y, double* g, void* user) noexcept;

/// Options of the integrator.
struct ImexParams {
  double dt = 0.01;                                             ///< fixed step [s]
  std::string implicit_table = "ARKODE_ARK324L2SA_DIRK_4_2_3";  ///< ARKODE DIRK table name
  std::string explicit_table = "ARKODE_ARK324L2SA_ERK_4_2_3";   ///< ERK table or ARKODE_ERK_NONE
};

/// "" when `implicit_table` (an ARKODE DIRK table name) and `explicit_table` (ARKODE_ERK_NONE, or
/// the ERK partner of an ARK pair: the same name with _ERK_ for _DIRK_) can be used together;
/// otherwise one line saying what is wrong. Checked against the SUNDIALS 6.4 table names without
/// calling ARKODE (which prints to stderr for an unknown name).
std::string CheckTableNames(const std::string& implicit_table, const std::string& explicit_table);

/// ARKStep wrapper for \dot y = A y + g(t, y) at a fixed step. Not copyable (owns ARKODE memory).
/// The integrated state y is not held here: each Step() starts from the y it is given, so the
/// caller's state stays a plain copyable value (snapshot, restore, replay).
class ImexIntegrator {
 public:
  /// Sets ARKODE up for the n x n matrix `a` and takes one throw-away step from y = 0 so that the
  /// factorisation happens now. Throws std::invalid_argument for an unknown table name or a bad
  /// size, std::runtime_error when ARKODE cannot be set up. Not real-time safe.
  ImexIntegrator(const Eigen::MatrixXd& a, ExplicitRhs rhs, void* user, const ImexParams& params);
  ~ImexIntegrator();
  ImexIntegrator(const ImexIntegrator&) = delete;
  ImexIntegrator& operator=(const ImexIntegrator&) = delete;

  /// Advances y (length size()) from t to t + dt. Real-time safe.
  IntegratorStatus Step(double t, double* y) noexcept;

  /// Number of states n [-].
  [[nodiscard]] int size() const { return n_; }
  /// Fixed step [s].
  [[nodiscard]] double dt() const { return dt_; }
  /// LU factorisations of (I - gamma A) done since construction (1 after construction) [-].
  [[nodiscard]] long factorisations() const { return factorisations_; }
  /// Order of the method pair as reported by the tables [-].
  [[nodiscard]] int order() const { return order_; }

 private:
  struct Callbacks;  // the ARKODE callbacks, with SUNDIALS signatures (in the .cpp)
  friend struct Callbacks;

  int n_ = 0;
  double dt_ = 0.0;
  int order_ = 0;
  bool imex_ = true;
  Eigen::MatrixXd a_;  // constant implicit matrix (n x n)
  ExplicitRhs rhs_ = nullptr;
  void* user_ = nullptr;
  Eigen::VectorXd scratch_;                  // g(t, y) in DIRK-only mode (n)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;  // factors of (I - gamma A) (n x n)
  double gamma_ = 0.0;                       // gamma of the current factors
  long factorisations_ = 0;                  // LU factorisations so far
  // the SUNDIALS objects (context, vector, linear solver, ARKStep memory), each owned by a
  // unique_ptr with its SUNDIALS destructor: a constructor that throws frees what it made
  struct Sundials;
  struct SundialsDeleter {
    void operator()(Sundials* s) const noexcept;
  };
  std::unique_ptr<Sundials, SundialsDeleter> sundials_;
};

}  // namespace aar
