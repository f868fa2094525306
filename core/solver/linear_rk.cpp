#include "core/solver/linear_rk.hpp"

#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace aar {
namespace {

// ARKODE treats a stage as implicit when |a_ii| exceeds this (TINY in arkode_impl.h) [-]
constexpr double kImplicitDiagonal = 1e-10;

bool IsImplicitStage(const RkTables& tables, int i) {
  return std::abs(tables.a_implicit(i, i)) > kImplicitDiagonal;
}

// copies an ARKODE table into (a, b, c) and frees it
void TakeTable(ARKodeButcherTable table, const std::string& name, ButcherMatrix& a,
               ButcherVector& b, ButcherVector& c, int& stages, int& order) {
  if (table == nullptr) throw std::invalid_argument("ARKODE has no Butcher table " + name);
  stages = table->stages;
  order = table->q;
  if (stages < 1 || stages > kMaxRkStages) {
    ARKodeButcherTable_Free(table);
    throw std::invalid_argument("Butcher table " + name + " has an unsupported stage count");
  }
  a.resize(stages, stages);
  b.resize(stages);
  c.resize(stages);
  for (int i = 0; i < stages; ++i) {
    for (int j = 0; j < stages; ++j) a(i, j) = table->A[i][j];
    b(i) = table->b[i];
    c(i) = table->c[i];
  }
  ARKodeButcherTable_Free(table);
}

}  // namespace

RkTables LoadRkTables(const std::string& implicit_table, const std::string& explicit_table) {
  if (const std::string why = CheckTableNames(implicit_table, explicit_table); !why.empty()) {
    throw std::invalid_argument("ARKODE tables: " + why);
  }
  RkTables t;
  int order_implicit = 0;
  TakeTable(ARKodeButcherTable_LoadDIRKByName(implicit_table.c_str()), implicit_table, t.a_implicit,
            t.b_implicit, t.c_implicit, t.stages, order_implicit);
  t.order = order_implicit;
  t.imex = !(explicit_table.empty() || explicit_table == "ARKODE_ERK_NONE");
  if (t.imex) {
    int stages = 0;
    int order_explicit = 0;
    TakeTable(ARKodeButcherTable_LoadERKByName(explicit_table.c_str()), explicit_table,
              t.a_explicit, t.b_explicit, t.c_explicit, stages, order_explicit);
    if (stages != t.stages) {
      throw std::invalid_argument("ARKODE tables " + implicit_table + " and " + explicit_table +
                                  " have different stage counts");
    }
    t.order = std::min(order_implicit, order_explicit);
  }
  return t;
}

LinearRkOperators::LinearRkOperators(const Eigen::MatrixXd& a, const ImexParams& params)
    : n_(static_cast<int>(a.rows())),
      dt_(params.dt),
      tables_(LoadRkTables(params.implicit_table, params.explicit_table)),
      a_(a) {
  if (a.rows() != a.cols() || a.rows() == 0) {
    throw std::invalid_argument("LinearRkOperators: the matrix must be square and non-empty");
  }
  if (!(params.dt > 0.0) || !std::isfinite(params.dt)) {
    throw std::invalid_argument("LinearRkOperators: the step must be positive and finite");
  }
  const RkTables& tb = tables_;
  const int s = tb.stages;
  const double h = dt_;
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n_, n_);

  // one inverse of I - h a_ii A per distinct implicit diagonal value
  std::vector<double> diagonals;
  for (int i = 0; i < s; ++i) {
    inverse_of_stage_[static_cast<std::size_t>(i)] = -1;
    if (!IsImplicitStage(tb, i)) continue;
    const double d = tb.a_implicit(i, i);
    std::size_t k = 0;
    while (k < diagonals.size() && diagonals[k] != d) ++k;
    if (k == diagonals.size()) {
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(identity - h * d * a_);
      if (!lu.isInvertible()) {
        throw std::runtime_error("LinearRkOperators: I - h a_ii A is singular");
      }
      diagonals.push_back(d);
      inverses_.push_back(lu.inverse());
    }
    inverse_of_stage_[static_cast<std::size_t>(i)] = static_cast<int>(k);
  }

  // R and h S: the stage recursion on matrices, once from (y_n, g) = (I, 0), once from (0, I)
  auto step_of = [&](const Eigen::MatrixXd& y0, const Eigen::MatrixXd& g) {
    std::vector<Eigen::MatrixXd> rates;  // A z_i, or F_i = A z_i + g of a DIRK alone
    Eigen::MatrixXd y1 = y0;
    for (int i = 0; i < s; ++i) {
      Eigen::MatrixXd sum = y0;
      for (int j = 0; j < i; ++j) {
        sum += h * tb.a_implicit(i, j) * rates[static_cast<std::size_t>(j)];
        if (tb.imex) sum += h * tb.a_explicit(i, j) * g;
      }
      Eigen::MatrixXd z = sum;
      if (IsImplicitStage(tb, i)) {
        const double d = tb.a_implicit(i, i);
        if (!tb.imex) sum += h * d * g;  // the predictor's g, held
        z = stage_inverse(i) * sum;
      }
      Eigen::MatrixXd rate = a_ * z;
      if (!tb.imex) rate += g;
      y1 += h * tb.b_implicit(i) * rate;
      if (tb.imex) y1 += h * tb.b_explicit(i) * g;
      rates.push_back(std::move(rate));
    }
    return y1;
  };
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(n_, n_);
  propagator_ = step_of(identity, zero);
  forcing_ = step_of(zero, identity) / h;
}

LinearRkWorkspace::LinearRkWorkspace(const LinearRkOperators& ops)
    : implicit_rates(Eigen::MatrixXd::Zero(ops.size(), ops.tables().stages)),
      explicit_rates(
          Eigen::MatrixXd::Zero(ops.size(), ops.tables().imex ? ops.tables().stages : 0)),
      stage(Eigen::VectorXd::Zero(ops.size())),
      sum(Eigen::VectorXd::Zero(ops.size())),
      predicted(Eigen::VectorXd::Zero(ops.size())),
      start(Eigen::VectorXd::Zero(ops.size())) {}

IntegratorStatus LinearRkStep(const LinearRkOperators& ops, LinearRkWorkspace& ws, double t,
                              double* y, ExplicitRhs rhs, void* user) noexcept {
  const int n = ops.size();
  const RkTables& tb = ops.tables();
  const int s = tb.stages;
  const double h = ops.dt();
  Eigen::Map<Eigen::VectorXd> yv(y, n);
  ws.start = yv;
  // g(t, x) into out, zero without a right-hand side
  auto evaluate = [&](double time, const double* x, double* out) {
    if (rhs == nullptr) {
      Eigen::Map<Eigen::VectorXd>(out, n).setZero();
    } else {
      rhs(time, x, out, user);
    }
  };
  for (int i = 0; i < s; ++i) {
    ws.sum = ws.start;
    for (int j = 0; j < i; ++j) {
      if (tb.imex && tb.a_explicit(i, j) != 0.0) {
        ws.sum += (h * tb.a_explicit(i, j)) * ws.explicit_rates.col(j);
      }
      if (tb.a_implicit(i, j) != 0.0) {
        ws.sum += (h * tb.a_implicit(i, j)) * ws.implicit_rates.col(j);
      }
    }
    const bool implicit_stage = IsImplicitStage(tb, i);
    const double t_implicit = t + tb.c_implicit(i) * h;
    if (implicit_stage) {
      const double hd = h * tb.a_implicit(i, i);
      if (!tb.imex) {
        // one Newton iteration from the predictor y_n: g enters at the predictor
        evaluate(t_implicit, ws.start.data(), ws.predicted.data());
        ws.sum += hd * ws.predicted;
      }
      ws.stage.noalias() = ops.stage_inverse(i) * ws.sum;
      // A z from (I - hd A) z = sum
      ws.implicit_rates.col(i) = (ws.stage - ws.sum) / hd;
    } else {
      ws.stage = ws.sum;
      ws.implicit_rates.col(i).noalias() = ops.matrix() * ws.stage;
    }
    if (tb.imex) {
      evaluate(t + tb.c_explicit(i) * h, ws.stage.data(), ws.explicit_rates.col(i).data());
    } else {
      evaluate(t_implicit, ws.stage.data(), ws.predicted.data());
      ws.implicit_rates.col(i) += ws.predicted;
    }
  }
  ws.sum = ws.start;
  for (int i = 0; i < s; ++i) {
    ws.sum += (h * tb.b_implicit(i)) * ws.implicit_rates.col(i);
    if (tb.imex) ws.sum += (h * tb.b_explicit(i)) * ws.explicit_rates.col(i);
  }
  if (!ws.sum.allFinite()) return IntegratorStatus::kNonFinite;
  yv = ws.sum;
  return IntegratorStatus::kOk;
}

HeldRemainderMaps::HeldRemainderMaps(const LinearRkOperators& ops, const Eigen::MatrixXd& input,
                                     const Eigen::MatrixXd& feedback) {
  const int n = ops.size();
  if (input.rows() != n) {
    throw std::invalid_argument("HeldRemainderMaps: the input matrix must have n rows");
  }
  const bool has_feedback = feedback.size() > 0;
  if (has_feedback && (feedback.rows() != input.cols() || feedback.cols() != n)) {
    throw std::invalid_argument("HeldRemainderMaps: the feedback matrix must be m x n");
  }
  gamma_ = ops.dt() * ops.forcing_response() * input;
  phi_ = ops.propagator();
  if (has_feedback) phi_ += gamma_ * feedback;
}

IntegratorStatus HeldRemainderStep(const HeldRemainderMaps& maps, const double* u, double* y,
                                   double* scratch) noexcept {
  const int n = maps.size();
  Eigen::Map<Eigen::VectorXd> yv(y, n);
  Eigen::Map<Eigen::VectorXd> next(scratch, n);
  next.noalias() = maps.phi() * yv;
  next.noalias() += maps.gamma() * Eigen::Map<const Eigen::VectorXd>(u, maps.inputs());
  if (!next.allFinite()) return IntegratorStatus::kNonFinite;
  yv = next;
  return IntegratorStatus::kOk;
}

}  // namespace aar
