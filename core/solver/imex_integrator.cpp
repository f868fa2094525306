#include "core/solver/imex_integrator.hpp"

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace aar {
namespace {

// ARKODE reports errors through this handler: silent (no I/O in the step), the status carries it.
void SilentErrors(int, const char*, const char*, char*, void*) {}

bool IsErkNone(const std::string& name) { return name.empty() || name == "ARKODE_ERK_NONE"; }

// the Butcher tables of SUNDIALS 6.4 (arkode_butcher_dirk.h, arkode_butcher_erk.h)
constexpr std::array<const char*, 23> kDirkTables = {"ARKODE_SDIRK_2_1_2",
                                                     "ARKODE_BILLINGTON_3_3_2",
                                                     "ARKODE_TRBDF2_3_3_2",
                                                     "ARKODE_KVAERNO_4_2_3",
                                                     "ARKODE_ARK324L2SA_DIRK_4_2_3",
                                                     "ARKODE_CASH_5_2_4",
                                                     "ARKODE_CASH_5_3_4",
                                                     "ARKODE_SDIRK_5_3_4",
                                                     "ARKODE_KVAERNO_5_3_4",
                                                     "ARKODE_ARK436L2SA_DIRK_6_3_4",
                                                     "ARKODE_KVAERNO_7_4_5",
                                                     "ARKODE_ARK548L2SA_DIRK_8_4_5",
                                                     "ARKODE_ARK437L2SA_DIRK_7_3_4",
                                                     "ARKODE_ARK548L2SAb_DIRK_8_4_5",
                                                     "ARKODE_ESDIRK324L2SA_4_2_3",
                                                     "ARKODE_ESDIRK325L2SA_5_2_3",
                                                     "ARKODE_ESDIRK32I5L2SA_5_2_3",
                                                     "ARKODE_ESDIRK436L2SA_6_3_4",
                                                     "ARKODE_ESDIRK43I6L2SA_6_3_4",
                                                     "ARKODE_QESDIRK436L2SA_6_3_4",
                                                     "ARKODE_ESDIRK437L2SA_7_3_4",
                                                     "ARKODE_ESDIRK547L2SA_7_4_5",
                                                     "ARKODE_ESDIRK547L2SA2_7_4_5"};

bool IsDirkTable(const std::string& name) {
  return std::find(kDirkTables.begin(), kDirkTables.end(), name) != kDirkTables.end();
}

}  // namespace

std::string CheckTableNames(const std::string& implicit_table, const std::string& explicit_table) {
  if (!IsDirkTable(implicit_table)) {
    return "'" + implicit_table +
           "' is not an ARKODE DIRK table (e.g. ARKODE_SDIRK_2_1_2, ARKODE_ARK324L2SA_DIRK_4_2_3)";
  }
  if (IsErkNone(explicit_table)) return "";
  std::string partner = implicit_table;
  const auto at = partner.find("_DIRK_");
  if (at != std::string::npos && partner.rfind("ARKODE_ARK", 0) == 0) {
    partner.replace(at, 6, "_ERK_");
  } else {
    partner.clear();
  }
  if (explicit_table != partner) {
    return "'" + explicit_table + "' is not the explicit partner of " + implicit_table +
           (partner.empty() ? " (which has none: use ARKODE_ERK_NONE)" : " (use " + partner + ")");
  }
  return "";
}

struct ImexIntegrator::Sundials {
  struct ContextFree {
    void operator()(SUNContext c) const noexcept { SUNContext_Free(&c); }
  };
  struct VectorFree {
    void operator()(N_Vector v) const noexcept { N_VDestroy(v); }
  };
  struct SolverFree {
    void operator()(SUNLinearSolver ls) const noexcept { SUNLinSolFree(ls); }
  };
  struct ArkodeFree {
    void operator()(void* mem) const noexcept { ARKStepFree(&mem); }
  };
  // declared in creation order: destroyed ARKStep first, the context last
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree> context;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree> y;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverFree> solver;
  std::unique_ptr<void, ArkodeFree> arkode;
};

void ImexIntegrator::SundialsDeleter::operator()(Sundials* s) const noexcept { delete s; }

struct ImexIntegrator::Callbacks {
  static int Implicit(sunrealtype t, N_Vector y, N_Vector ydot, void* self) noexcept {
    auto* me = static_cast<ImexIntegrator*>(self);
    const Eigen::Map<const Eigen::VectorXd> yv(N_VGetArrayPointer(y), me->n_);
    Eigen::Map<Eigen::VectorXd> out(N_VGetArrayPointer(ydot), me->n_);
    out.noalias() = me->a_ * yv;
    if (!me->imex_ && me->rhs_ != nullptr) {
      me->rhs_(t, yv.data(), me->scratch_.data(), me->user_);
      out += me->scratch_;
    }
    return 0;
  }

  static int Explicit(sunrealtype t, N_Vector y, N_Vector ydot, void* self) noexcept {
    auto* me = static_cast<ImexIntegrator*>(self);
    double* out = N_VGetArrayPointer(ydot);
    if (me->rhs_ == nullptr) {
      std::memset(out, 0, sizeof(double) * static_cast<std::size_t>(me->n_));
      return 0;
    }
    me->rhs_(t, N_VGetArrayPointer(y), out, me->user_);
    return 0;
  }

  // matrix-embedded linear solver: ARKODE asks it to solve (I - gamma A) x = b
  static SUNLinearSolver_Type Type(SUNLinearSolver) noexcept {
    return SUNLINEARSOLVER_MATRIX_EMBEDDED;
  }

  static SUNLinearSolver_ID Id(SUNLinearSolver) noexcept { return SUNLINEARSOLVER_CUSTOM; }

  // the factors of (I - gamma A) for ARKODE's current gamma, computed again only if gamma changed
  static int EnsureFactors(ImexIntegrator* me) noexcept {
    double gamma = 0.0;
    if (ARKStepGetCurrentGamma(me->sundials_->arkode.get(), &gamma) != ARK_SUCCESS) return -1;
    if (gamma == me->gamma_ && me->factorisations_ > 0) return 0;
    // a new gamma: only at the first step (fixed step, equal diagonal); never in real time
    me->lu_.compute(Eigen::MatrixXd::Identity(me->n_, me->n_) - gamma * me->a_);
    me->gamma_ = gamma;
    ++me->factorisations_;
    return 0;
  }

  static int Setup(SUNLinearSolver ls, SUNMatrix) noexcept {
    return EnsureFactors(static_cast<ImexIntegrator*>(ls->content));
  }

  static int Solve(SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) noexcept {
    auto* me = static_cast<ImexIntegrator*>(ls->content);
    if (EnsureFactors(me) != 0) return -1;
    Eigen::Map<Eigen::VectorXd> xv(N_VGetArrayPointer(x), me->n_);
    const Eigen::Map<const Eigen::VectorXd> bv(N_VGetArrayPointer(b), me->n_);
    xv = me->lu_.solve(bv);
    return 0;
  }

  static int Free(SUNLinearSolver ls) noexcept {
    ls->content = nullptr;
    SUNLinSolFreeEmpty(ls);
    return 0;
  }
};

ImexIntegrator::ImexIntegrator(const Eigen::MatrixXd& a, ExplicitRhs rhs, void* user,
                               const ImexParams& params)
    : n_(static_cast<int>(a.rows())),
      dt_(params.dt),
      imex_(!IsErkNone(params.explicit_table)),
      a_(a),
      rhs_(rhs),
      user_(user),
      scratch_(Eigen::VectorXd::Zero(a.rows())) {
  if (a.rows() != a.cols() || a.rows() == 0) {
    throw std::invalid_argument("ImexIntegrator: the implicit matrix must be square and non-empty");
  }
  if (!(params.dt > 0.0) || !std::isfinite(params.dt)) {
    throw std::invalid_argument("ImexIntegrator: the step must be positive and finite");
  }
  if (const std::string why = CheckTableNames(params.implicit_table, params.explicit_table);
      !why.empty()) {
    throw std::invalid_argument("ARKODE tables: " + why);
  }
  sundials_.reset(new Sundials);
  Sundials& h = *sundials_;
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  h.context.reset(ctx);
  h.y.reset(N_VNew_Serial(n_, ctx));
  N_Vector y = h.y.get();
  if (y == nullptr) throw std::runtime_error("ARKODE set-up failed (out of memory?)");
  N_VConst(0.0, y);
  ARKRhsFn fe = imex_ ? &Callbacks::Explicit : nullptr;
  h.arkode.reset(ARKStepCreate(fe, &Callbacks::Implicit, 0.0, y, ctx));
  h.solver.reset(SUNLinSolNewEmpty(ctx));
  void* mem = h.arkode.get();
  SUNLinearSolver ls = h.solver.get();
  if (mem == nullptr || ls == nullptr) {
    throw std::runtime_error("ARKODE set-up failed (out of memory?)");
  }
  int flag = ARKStepSetErrHandlerFn(mem, &SilentErrors, nullptr);
  flag |= ARKStepSetUserData(mem, this);
  flag |= ARKStepSetTableName(mem, params.implicit_table.c_str(),
                              imex_ ? params.explicit_table.c_str() : "ARKODE_ERK_NONE");
  flag |= ARKStepSetFixedStep(mem, dt_);
  ls->content = this;
  ls->ops->gettype = &Callbacks::Type;
  ls->ops->getid = &Callbacks::Id;
  ls->ops->setup = &Callbacks::Setup;
  ls->ops->solve = &Callbacks::Solve;
  ls->ops->free = &Callbacks::Free;
  flag |= ARKStepSetLinearSolver(mem, ls, nullptr);
  flag |= ARKStepSetLinear(mem, 0);
  flag |= ARKStepSetMaxNumSteps(mem, 2);
  if (flag != ARK_SUCCESS) throw std::runtime_error("ARKODE option set-up failed");
  int q = 0;
  int p = 0;
  {
    ARKodeButcherTable bi = nullptr;
    ARKodeButcherTable be = nullptr;
    ARKStepGetCurrentButcherTables(mem, &bi, &be);
    q = bi != nullptr ? bi->q : 0;
    p = be != nullptr ? be->q : q;
  }
  order_ = imex_ ? std::min(p, q) : q;
  // the first step factorises the matrix; take it now, outside real time, and discard it
  scratch_.setZero();
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(n_);
  if (Step(0.0, zero.data()) != IntegratorStatus::kOk) {
    throw std::runtime_error("ARKODE could not take a first step with this system");
  }
}

ImexIntegrator::~ImexIntegrator() = default;

IntegratorStatus ImexIntegrator::Step(double t, double* y) noexcept {
  N_Vector v = sundials_->y.get();
  void* arkode = sundials_->arkode.get();
  double* data = N_VGetArrayPointer(v);
  std::memcpy(data, y, sizeof(double) * static_cast<std::size_t>(n_));
  if (ARKStepReset(arkode, t, v) != ARK_SUCCESS) return IntegratorStatus::kSolverFailure;
  double t_reached = t;
  if (ARKStepEvolve(arkode, t + dt_, v, &t_reached, ARK_ONE_STEP) < 0) {
    return IntegratorStatus::kSolverFailure;
  }
  for (int i = 0; i < n_; ++i) {
    if (!std::isfinite(data[i])) return IntegratorStatus::kNonFinite;
  }
  std::memcpy(y, data, sizeof(double) * static_cast<std::size_t>(n_));
  return IntegratorStatus::kOk;
}

}  // namespace aar
