#include "core/hose/steady_state.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace aar {
namespace {

/// Integrated state along s: position p [m], internal force F = T t [N], stretched arc from the
/// coupling point, which decreases towards the root since s does [m].
using State = Eigen::Matrix<double, 7, 1>;

/// Newton iterations per KINSOL solve.
constexpr long kNewtonIterations = 100;
/// Continuation subdivisions tried, from the free solution to the held position.
constexpr int kContinuationSteps[] = {8, 64};

std::string Format(const char* fmt, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c, d);
  return buffer;
}

/// What one integration from the drogue to the root needs.
class Shooter {
 public:
  Shooter(const SteadyStateParams& params, const SteadyWind& wind)
      : params_(params),
        wind_(wind),
        u_inf_A_(params.airspeed *
                 Vec3(-std::cos(params.sideslip), -std::sin(params.sideslip), 0.0)),
        g_A_(params.gravity * params.gravity_direction_A) {}

  /// Air velocity relative to hose and basket at p_A [m/s].
  [[nodiscard]] Vec3 RelativeWind(const Vec3& p_A) const {
    return wind_ ? Vec3(u_inf_A_ + wind_(p_A)) : u_inf_A_;
  }

  /// The basket's trim at p_A.
  [[nodiscard]] DrogueTrim Trim(const Vec3& p_A) const {
    return SolveDrogueTrim(params_.drogue, params_.air.density, RelativeWind(p_A), g_A_);
  }

  /// Derivative of the state with respect to s, and the sample quantities at (s, y).
  SteadyStatus Derivative(double s, const State& y, State* dy, SteadySample* sample) const {
    const Vec3 p = y.segment<3>(0);
    const Vec3 force = y.segment<3>(3);
    const double tension = force.norm();
    if (!std::isfinite(tension) || !p.allFinite()) return SteadyStatus::kNonFinite;
    if (!(tension > 0.0)) return SteadyStatus::kSlack;
    const double strain = tension / params_.axial_stiffness;
    if (strain > params_.max_strain) return SteadyStatus::kTensionLimit;
    const Vec3 t = force / tension;
    const Vec3 v_rel = RelativeWind(p);
    const Vec3 f_aero = HoseAeroLoad(params_.hose_aero, params_.air, v_rel, t, s);
    const double stretch = 1.0 + strain;
    const Vec3 df = -(params_.linear_density * g_A_ + stretch * f_aero);
    dy->segment<3>(0) = stretch * t;
    dy->segment<3>(3) = df;
    (*dy)(6) = stretch;
    if (sample != nullptr) {
      sample->s = s;
      sample->p_A = p;
      sample->tangent_A = t;
      sample->tension = tension;
      sample->dtension_ds = t.dot(df);
      sample->stretch = stretch;
      sample->curvature_A = (df - t.dot(df) * t) / (tension * stretch);
      sample->v_rel_A = v_rel;
      sample->aero_load_A = f_aero;
    }
    return SteadyStatus::kOk;
  }

  /// Integrates from s = L (p_L, F_L) to s = 0 with classical RK4 at step L/N. Writes the
  /// root state to `root` and, when `samples` is given, the N + 1 stations.
  SteadyStatus Shoot(const Vec3& p_L, const Vec3& force_L, State* root,
                     std::vector<SteadySample>* samples) const {
    const int n = params_.steps;
    const double h = -params_.length / n;
    State y;
    y << p_L, force_L, 0.0;
    if (samples != nullptr) samples->assign(static_cast<std::size_t>(n) + 1, SteadySample{});
    State k1, k2, k3, k4;
    for (int i = n; i >= 0; --i) {
      const double s = params_.length * i / n;
      SteadySample* sample =
          samples != nullptr ? &(*samples)[static_cast<std::size_t>(i)] : nullptr;
      SteadyStatus status = Derivative(s, y, &k1, sample);
      if (status != SteadyStatus::kOk) return status;
      if (i == 0) break;
      if ((status = Derivative(s + 0.5 * h, y + 0.5 * h * k1, &k2, nullptr)) != SteadyStatus::kOk ||
          (status = Derivative(s + 0.5 * h, y + 0.5 * h * k2, &k3, nullptr)) != SteadyStatus::kOk ||
          (status = Derivative(s + h, y + h * k3, &k4, nullptr)) != SteadyStatus::kOk) {
        return status;
      }
      y += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    *root = y;
    return SteadyStatus::kOk;
  }

  [[nodiscard]] const SteadyStateParams& params() const { return params_; }

 private:
  const SteadyStateParams& params_;
  const SteadyWind& wind_;
  Vec3 u_inf_A_;  // free stream relative to the tanker [m/s]
  Vec3 g_A_;      // gravity [m/s^2]
};

std::string ShootFailure(SteadyStatus status, const SteadyStateParams& params) {
  switch (status) {
    case SteadyStatus::kSlack:
      return "the hose tension vanished (the hose would be slack)";
    case SteadyStatus::kTensionLimit:
      return Format("the hose strain exceeded max_strain = %g (tension above %g N)",
                    params.max_strain, params.max_strain * params.axial_stiffness);
    case SteadyStatus::kNonFinite:
      return "the hose state turned non-finite";
    default:
      return SteadyStatusName(status);
  }
}

/// Fills the summary of `out` from its samples, shifting them by `shift` [m].
void Finish(SteadyStateResult& out, const Vec3& shift, double stretched_length) {
  for (SteadySample& sample : out.samples) sample.p_A += shift;
  const SteadySample& root = out.samples.front();
  const SteadySample& end = out.samples.back();
  out.p_drogue_A = end.p_A;
  out.tension_root = root.tension;
  out.tension_drogue = end.tension;
  out.root_angle = std::atan2(root.tangent_A.z(), root.tangent_A.head<2>().norm());
  out.stretched_length = stretched_length;
  out.status = SteadyStatus::kOk;
  out.message.clear();
}

/// KINSOL owned for one held-end solve (SUNDIALS 6: everything hangs off a SUNContext).
class Kinsol {
 public:
  Kinsol() {
    if (SUNContext_Create(nullptr, &ctx_) != 0) return;
    u_ = N_VNew_Serial(3, ctx_);
    scale_ = N_VNew_Serial(3, ctx_);
    jacobian_ = SUNDenseMatrix(3, 3, ctx_);
    if (u_ == nullptr || scale_ == nullptr || jacobian_ == nullptr) return;
    solver_ = SUNLinSol_Dense(u_, jacobian_, ctx_);
    mem_ = KINCreate(ctx_);
    if (solver_ == nullptr || mem_ == nullptr) return;
    N_VConst(1.0, scale_);
    ready_ = KINInit(mem_, Residual, u_) == KIN_SUCCESS &&
             KINSetLinearSolver(mem_, solver_, jacobian_) == KIN_SUCCESS &&
             KINSetErrHandlerFn(mem_, Silent, nullptr) == KIN_SUCCESS &&
             KINSetNumMaxIters(mem_, kNewtonIterations) == KIN_SUCCESS;
  }
  ~Kinsol() {
    if (mem_ != nullptr) KINFree(&mem_);
    if (solver_ != nullptr) SUNLinSolFree(solver_);
    if (jacobian_ != nullptr) SUNMatDestroy(jacobian_);
    if (scale_ != nullptr) N_VDestroy(scale_);
    if (u_ != nullptr) N_VDestroy(u_);
    if (ctx_ != nullptr) SUNContext_Free(&ctx_);
  }
  Kinsol(const Kinsol&) = delete;
  Kinsol& operator=(const Kinsol&) = delete;

  /// Finds F(L) with p(0) = 0 for the coupling held at p_L, from `guess` [N]. True on success.
  bool Solve(const Shooter& shooter, const Vec3& p_L, double force_scale, Vec3* force_L,
             int* iterations) {
    if (!ready_) return false;
    Problem problem{&shooter, p_L, force_scale};
    const double tolerance = shooter.params().closure_tolerance / shooter.params().length;
    if (KINSetUserData(mem_, &problem) != KIN_SUCCESS ||
        KINSetFuncNormTol(mem_, tolerance) != KIN_SUCCESS) {
      return false;
    }
    double* u = N_VGetArrayPointer(u_);
    for (int i = 0; i < 3; ++i) u[i] = (*force_L)(i) / force_scale;
    const int flag = KINSol(mem_, u_, KIN_LINESEARCH, scale_, scale_);
    long n_iter = 0;
    KINGetNumNonlinSolvIters(mem_, &n_iter);
    *iterations += static_cast<int>(n_iter);
    if (flag < 0) return false;
    const Vec3 solution = force_scale * Vec3(u[0], u[1], u[2]);
    // KINSOL may stop on a small step away from a root: accept only a closed shape
    State root;
    if (shooter.Shoot(p_L, solution, &root, nullptr) != SteadyStatus::kOk ||
        !(root.head<3>().norm() <= shooter.params().closure_tolerance)) {
      return false;
    }
    *force_L = solution;
    return true;
  }

 private:
  struct Problem {
    const Shooter* shooter;
    Vec3 p_L;
    double force_scale;
  };

  static int Residual(N_Vector u, N_Vector r, void* user_data) {
    const auto* problem = static_cast<const Problem*>(user_data);
    const double* uu = N_VGetArrayPointer(u);
    double* rr = N_VGetArrayPointer(r);
    const Vec3 force = problem->force_scale * Vec3(uu[0], uu[1], uu[2]);
    State root;
    if (problem->shooter->Shoot(problem->p_L, force, &root, nullptr) != SteadyStatus::kOk) {
      return 1;  // recoverable: the line search backs off
    }
    const double length = problem->shooter->params().length;
    for (int i = 0; i < 3; ++i) rr[i] = root(i) / length;
    return 0;
  }

  static void Silent(int, const char*, const char*, char*, void*) {}

  SUNContext ctx_ = nullptr;
  N_Vector u_ = nullptr;
  N_Vector scale_ = nullptr;
  SUNMatrix jacobian_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  void* mem_ = nullptr;
  bool ready_ = false;
};

SteadyStateResult Failed(SteadyStatus status, std::string message) {
  SteadyStateResult out;
  out.status = status;
  out.message = std::move(message);
  return out;
}

SteadyStateResult SolveFree(const SteadyStateParams& params, const SteadyWind& wind) {
  const Shooter shooter(params, wind);
  SteadyStateResult out;
  Vec3 p_L = Vec3::Zero();
  State root;
  for (int it = 1; it <= params.max_closure_iterations; ++it) {
    out.drogue = shooter.Trim(p_L);
    if (!out.drogue.ok) {
      return Failed(SteadyStatus::kUnstableDrogue,
                    "the basket has no restoring moment (drogue.moment_curve_slope_per_rad >= 0)");
    }
    const SteadyStatus status = shooter.Shoot(p_L, out.drogue.force_on_hose, &root, &out.samples);
    if (status != SteadyStatus::kOk) return Failed(status, ShootFailure(status, params));
    out.iterations = it;
    const Vec3 miss = root.head<3>();
    // in a position-independent flow the shape only translates: one pass closes it exactly
    if (!wind || miss.norm() <= params.closure_tolerance) {
      Finish(out, -miss, -root(6));
      return out;
    }
    p_L -= miss;
  }
  return Failed(SteadyStatus::kNoConvergence,
                Format("the root closure did not converge in %g iterations",
                       static_cast<double>(params.max_closure_iterations)));
}

SteadyStateResult SolveHeld(const SteadyStateParams& params, const Vec3& p_hold_A,
                            const SteadyWind& wind) {
  const double reach = params.length * (1.0 + params.max_strain);
  const std::string where =
      Format("hold position (%.3f, %.3f, %.3f) m", p_hold_A.x(), p_hold_A.y(), p_hold_A.z());
  if (!p_hold_A.allFinite()) return Failed(SteadyStatus::kUnreachable, where + " is not finite");
  if (p_hold_A.norm() > reach) {
    return Failed(SteadyStatus::kUnreachable,
                  where + Format(" is %.3f m from the hose exit, beyond the hose length stretched "
                                 "to max_strain (%.3f m)",
                                 p_hold_A.norm(), reach));
  }
  const Shooter shooter(params, wind);
  SteadyStateResult out;
  out.drogue = shooter.Trim(p_hold_A);
  if (!out.drogue.ok) {
    return Failed(SteadyStatus::kUnstableDrogue,
                  "the basket has no restoring moment (drogue.moment_curve_slope_per_rad >= 0)");
  }
  const Vec3 basket_force = out.drogue.force_on_hose;
  const double force_scale =
      std::max({basket_force.norm(), params.linear_density * params.gravity * params.length, 1.0});
  Kinsol kinsol;
  int iterations = 0;

  // first try: a straight hose pulled by the basket's force, from the held position
  Vec3 force_L = basket_force.norm() * (p_hold_A.norm() > 0.0 ? Vec3(p_hold_A.normalized())
                                                              : Vec3(basket_force.normalized()));
  bool solved = kinsol.Solve(shooter, p_hold_A, force_scale, &force_L, &iterations);

  // fallback: continuation from the free equilibrium to the held position
  if (!solved) {
    const SteadyStateResult free = SolveFree(params, wind);
    for (int n : kContinuationSteps) {
      if (!free.ok() || solved) break;
      force_L = free.samples.back().tension * free.samples.back().tangent_A;
      solved = true;
      for (int k = 1; k <= n && solved; ++k) {
        const Vec3 p =
            free.p_drogue_A + (static_cast<double>(k) / n) * (p_hold_A - free.p_drogue_A);
        solved = kinsol.Solve(shooter, p, force_scale, &force_L, &iterations);
      }
    }
  }
  if (!solved) {
    return Failed(SteadyStatus::kUnreachable,
                  where +
                      " cannot be reached: no hose equilibrium with positive tension and "
                      "strain below max_strain ends there");
  }
  State root;
  const SteadyStatus status = shooter.Shoot(p_hold_A, force_L, &root, &out.samples);
  if (status != SteadyStatus::kOk) return Failed(status, ShootFailure(status, params));
  out.iterations = iterations;
  out.probe_force_A = force_L - basket_force;
  Finish(out, -root.head<3>(), -root(6));
  return out;
}

}  // namespace

std::string CheckSteadyStateParams(const SteadyStateParams& p) {
  struct Positive {
    const char* name;
    double value;
  };
  const Positive positives[] = {
      {"length", p.length},
      {"linear_density", p.linear_density},
      {"axial_stiffness", p.axial_stiffness},
      {"outer_diameter", p.hose_aero.outer_diameter},
      {"air density", p.air.density},
      {"air viscosity", p.air.viscosity},
      {"drogue radius", p.drogue.radius},
      {"max_strain", p.max_strain},
      {"closure_tolerance", p.closure_tolerance},
  };
  for (const auto& [name, value] : positives) {
    if (!(std::isfinite(value) && value > 0.0)) {
      return std::string("steady state: ") + name + Format(" = %g must be finite and > 0", value);
    }
  }
  const double non_negative[] = {p.hose_aero.c_ft, p.hose_aero.c_fn, p.airspeed,
                                 p.gravity,        p.drogue.mass,    p.drogue.drag_coefficient};
  for (double v : non_negative) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      return Format("steady state: a coefficient, speed, gravity or mass is %g (must be >= 0)", v);
    }
  }
  // the direction is a unit vector to round-off (a few eps of normalisation)
  constexpr double kUnitTolerance = 1e-12;
  if (!p.gravity_direction_A.allFinite() ||
      !(std::abs(p.gravity_direction_A.norm() - 1.0) <= kUnitTolerance)) {
    return Format("steady state: gravity_direction_A (%g, %g, %g) must be a unit vector",
                  p.gravity_direction_A.x(), p.gravity_direction_A.y(), p.gravity_direction_A.z());
  }
  if (!std::isfinite(p.sideslip) || !std::isfinite(p.drogue.lift_slope) ||
      !std::isfinite(p.drogue.moment_slope) || !std::isfinite(p.drogue.cg_offset)) {
    return "steady state: sideslip and basket coefficients must be finite";
  }
  if (p.steps < 1 || p.steps > kMaxSteadySteps) {
    return Format("steady state: steps = %g must be in [1, %g]", static_cast<double>(p.steps),
                  static_cast<double>(kMaxSteadySteps));
  }
  if (p.max_closure_iterations < 1) return "steady state: max_closure_iterations must be >= 1";
  return "";
}

SteadyStateResult SolveFreeSteadyState(const SteadyStateParams& params, const SteadyWind& wind_A) {
  try {
    if (std::string bad = CheckSteadyStateParams(params); !bad.empty()) {
      return Failed(SteadyStatus::kBadParams, bad);
    }
    return SolveFree(params, wind_A);
  } catch (const std::exception& e) {
    return Failed(SteadyStatus::kNoConvergence, std::string("steady state: ") + e.what());
  }
}

SteadyStateResult SolveHeldSteadyState(const SteadyStateParams& params, const Vec3& p_hold_A,
                                       const SteadyWind& wind_A) {
  try {
    if (std::string bad = CheckSteadyStateParams(params); !bad.empty()) {
      return Failed(SteadyStatus::kBadParams, bad);
    }
    return SolveHeld(params, p_hold_A, wind_A);
  } catch (const std::exception& e) {
    return Failed(SteadyStatus::kNoConvergence, std::string("steady state: ") + e.what());
  }
}

const char* SteadyStatusName(SteadyStatus status) {
  switch (status) {
    case SteadyStatus::kOk:
      return "ok";
    case SteadyStatus::kUnreachable:
      return "unreachable";
    case SteadyStatus::kTensionLimit:
      return "tension limit";
    case SteadyStatus::kSlack:
      return "slack";
    case SteadyStatus::kUnstableDrogue:
      return "unstable drogue";
    case SteadyStatus::kNoConvergence:
      return "no convergence";
    case SteadyStatus::kNonFinite:
      return "non-finite";
    case SteadyStatus::kBadParams:
      return "bad parameters";
  }
  return "unknown";
}

}  // namespace aar
