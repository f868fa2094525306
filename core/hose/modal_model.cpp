#include "core/hose/modal_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "core/common/units.hpp"
#include "core/drogue/basket_body.hpp"
#include "core/hose/normal_mode_basis.hpp"

namespace aar {
namespace {

/// Index of entry (j, k) of a row-major table of `columns` columns [-].
std::size_t TableIndex(int j, int columns, int k) noexcept {
  return static_cast<std::size_t>(j) * static_cast<std::size_t>(columns) +
         static_cast<std::size_t>(k);
}

}  // namespace

ModalModel::SteadyAt ModalModel::Interpolate(double s) const noexcept {
  const auto& samples = steady_.samples;
  const int last = static_cast<int>(samples.size()) - 1;
  const double h = length_ / last;
  const double x = std::clamp(s / h, 0.0, static_cast<double>(last));
  const int j = std::min(static_cast<int>(x), last - 1);
  const double f = x - j;
  const SteadySample& a = samples[static_cast<std::size_t>(j)];
  const SteadySample& b = samples[static_cast<std::size_t>(j) + 1];
  SteadyAt out;
  out.r = (1.0 - f) * a.p_A + f * b.p_A;
  out.t = ((1.0 - f) * a.tangent_A + f * b.tangent_A).normalized();
  const Vec3 n_raw = (1.0 - f) * frame_n_[static_cast<std::size_t>(j)] +
                     f * frame_n_[static_cast<std::size_t>(j) + 1];
  out.n = (n_raw - n_raw.dot(out.t) * out.t).normalized();
  out.b = out.t.cross(out.n);
  out.stretch = (1.0 - f) * a.stretch + f * b.stretch;
  out.tension = (1.0 - f) * a.tension + f * b.tension;
  // curvature per unstretched length: dt/ds = stretch * dt/d(stretched length)
  out.kappa = (1.0 - f) * a.stretch * a.curvature_A + f * b.stretch * b.curvature_A;
  out.kappa -= out.kappa.dot(out.t) * out.t;
  return out;
}

ModalModel::ModalModel(const ModalModelParams& params, const SteadyStateResult& steady)
    : params_(params), steady_(steady), length_(params.steady.length) {
  if (!steady.ok() || steady.samples.size() < 3) {
    throw std::invalid_argument("modal model: the steady state is not solved: " + steady.message);
  }
  if (params.axial_functions < 1 || params.axial_functions > kMaxModesPerDirection ||
      params.lateral_functions < 1 || params.lateral_functions > kMaxModesPerDirection) {
    throw std::invalid_argument("modal model: functions per direction must be in [1, 32]");
  }

  // parallel-transport normal along the steady samples (no twist about the tangent)
  frame_n_.resize(steady.samples.size());
  frame_n_[0] = NormalInVerticalPlane(steady.samples[0].tangent_A);
  for (std::size_t i = 1; i < steady.samples.size(); ++i) {
    const Vec3& t0 = steady.samples[i - 1].tangent_A;
    const Vec3& t1 = steady.samples[i].tangent_A;
    const Quat turn = Quat::FromTwoVectors(t0, t1);
    Vec3 n = turn * frame_n_[i - 1];
    frame_n_[i] = (n - n.dot(t1) * t1).normalized();
  }

  // the bases
  const SteadyStateParams& sp = params.steady;
  bases_.push_back(Basis::AxialFixedFree(params.axial_functions));
  if (params.basis == ModalBasisKind::kEigenfunctions) {
    bases_.push_back(Basis::Bending(params.root, params.lateral_functions));
  } else {
    TransverseOperator op;
    op.length = length_;
    op.tip_mass = sp.drogue.mass;
    op.mu = [mu = sp.linear_density](double) { return mu; };
    op.tension = [this](double s) { return Interpolate(s).tension; };
    op.EI = [ei = params.bending_stiffness](double) { return ei; };
    bases_.push_back(NormalModeBasis(params.root, params.lateral_functions, op));
  }
  bases_.push_back(bases_[1]);
  int total = 0;
  for (int d = 0; d < 3; ++d) {
    n_dir_[static_cast<std::size_t>(d)] = bases_[static_cast<std::size_t>(d)].size();
    offset_[static_cast<std::size_t>(d)] = total;
    total += n_dir_[static_cast<std::size_t>(d)];
  }
  n_ = total + 2;

  // quadrature on u in [0, 1]
  n_quad_ = params.quadrature_points;
  if (n_quad_ <= 0) {
    for (const Basis& b : bases_) n_quad_ = std::max(n_quad_, DefaultQuadraturePoints(b));
  }
  n_quad_ = std::clamp(n_quad_, 8, kMaxQuadraturePoints);
  const QuadratureRule rule = GaussLegendre(n_quad_, 0.0, 1.0);
  s_ = length_ * rule.nodes;
  w_ds_ = length_ * rule.weights;
  stretch0_.resize(n_quad_);
  tension0_.resize(n_quad_);
  for (int i = 0; i < n_quad_; ++i) {
    const SteadyAt st = Interpolate(s_(i));
    const auto k = static_cast<std::size_t>(i);
    r0_[k] = st.r;
    e_t_[k] = st.t;
    e_n_[k] = st.n;
    e_b_[k] = st.b;
    kappa_[k] = st.kappa;
    stretch0_(i) = st.stretch;
    tension0_(i) = st.tension;
  }
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const BasisSamples samples = bases_[dd].Sample(rule.nodes);
    b_[dd] = samples.b;
    db_[dd] = samples.d1 / length_;
    ddb_[dd] = samples.d2 / (length_ * length_);
    b_end_[dd].resize(n_dir_[dd]);
    for (int k = 0; k < n_dir_[dd]; ++k) b_end_[dd](k) = bases_[dd].Evaluate(k, 1.0).b;
  }
  const SteadyAt end = Interpolate(length_);
  e_end_ = {end.t, end.n, end.b};

  // basket: trim axis and the two rotation axes normal to it
  axis0_ = steady.drogue.axis_forward.normalized();
  e_rot_[0] = NormalInVerticalPlane(axis0_);
  e_rot_[1] = axis0_.cross(e_rot_[0]);

  // steady air at the quadrature points and the basket
  steady_input_ = ModalLoadsInput{};
  steady_input_.density = sp.air.density;
  {
    const auto& samples = steady.samples;
    const int last = static_cast<int>(samples.size()) - 1;
    const double h = length_ / last;
    for (int i = 0; i < n_quad_; ++i) {
      const double x = std::clamp(s_(i) / h, 0.0, static_cast<double>(last));
      const int j = std::min(static_cast<int>(x), last - 1);
      const double f = x - j;
      steady_input_.air_A[static_cast<std::size_t>(i)] =
          (1.0 - f) * samples[static_cast<std::size_t>(j)].v_rel_A +
          f * samples[static_cast<std::size_t>(j) + 1].v_rel_A;
    }
    steady_input_.air_basket_A = samples.back().v_rel_A;
  }

  // the transverse functions' inextensional companions, then the mass of the trial functions
  BuildCompanions();
  BuildMass();
  mass_inverse_ = mass_.inverse();
  {
    // normal matrix of the mass-weighted least squares of AdoptCoordinates: symmetric positive
    // definite (hose mass density and the basket's mass at the end)
    const Eigen::LLT<Eigen::MatrixXd> llt(mass_.topLeftCorner(total, total));
    if (llt.info() != Eigen::Success) {
      throw std::invalid_argument("modal model: the translational mass matrix is not positive");
    }
    projection_inverse_ = llt.solve(Eigen::MatrixXd::Identity(total, total));
  }
  {
    // the axial strain fit of AdoptCoordinates: min int (d eps / d c_t . dc - r)^2 ds with
    // d eps / d c_{t,k} = t . (B_k'/L e_t + B_k kappa) = B_k'/L to first order
    const int nt = n_dir_[0];
    const Eigen::MatrixXd j = db_[0].topLeftCorner(n_quad_, nt);
    const Eigen::MatrixXd jw = j.transpose() * w_ds_.head(n_quad_).asDiagonal();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(jw * j);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) {
      throw std::invalid_argument("modal model: the axial functions do not span a strain field");
    }
    strain_fit_ = ldlt.solve(jw);
  }

  // linearisation by central differences of the nonlinear forces at q = 0
  k_elastic_ = Eigen::MatrixXd::Zero(n_, n_);
  k_aero_ = Eigen::MatrixXd::Zero(n_, n_);
  damping_ = Eigen::MatrixXd::Zero(n_, n_);
  CoordinateVector q = CoordinateVector::Zero(n_);
  CoordinateVector v = CoordinateVector::Zero(n_);
  CoordinateVector plus(n_), minus(n_);
  ModalShape shape;
  Shape(q.data(), v.data(), shape);
  q_el0_.resize(n_);
  q_aero0_.resize(n_);
  ElasticForces(shape, q_el0_.data());
  AeroForces(shape, steady_input_, q_aero0_.data());
  const double hq = params.fd_step_position;
  const double hv = params.fd_step_velocity;
  // -dQ/dx_j by central differences, x_j a coordinate of q or of q dot, step h
  auto derivative = [&](double& x, double h, bool aero) {
    for (const double sign : {1.0, -1.0}) {
      x = sign * h;
      Shape(q.data(), v.data(), shape);
      CoordinateVector& out = sign > 0.0 ? plus : minus;
      if (aero) {
        AeroForces(shape, steady_input_, out.data());
      } else {
        ElasticForces(shape, out.data());
      }
    }
    x = 0.0;
    return CoordinateVector(-(plus - minus) / (2.0 * h));
  };
  for (int j = 0; j < n_; ++j) {
    k_elastic_.col(j) = derivative(q(j), hq, false);
    k_aero_.col(j) = derivative(q(j), hq, true);
    damping_.col(j) = derivative(v(j), hv, true);
  }
  stiffness_ = k_elastic_ + k_aero_;

  // the force balance of the steady state (the tension's reference) and the published map
  {
    Shape(q.data(), v.data(), shape, false);
    std::array<Vec3, kMaxQuadraturePoints> f{};
    DrogueAeroLoads basket;
    PointAeroLoads(shape, steady_input_, f, basket);
    rest_point_loads_.fill(Vec3::Zero());
    rest_end_load_.setZero();
    std::array<Vec3, kMaxQuadraturePoints> point{};
    Vec3 end_load = Vec3::Zero();
    BalanceLoads(shape, f, basket, v.data(), steady_input_, point, end_load);
    rest_point_loads_ = point;
    rest_end_load_ = end_load;
    rest_aero_point_ = f;
    rest_basket_ = basket;
    const SteadyAt root = Interpolate(0.0);
    tension_root0_ = root.tension;
    tangent_root0_ = root.t;
  }
  BuildTensionWeights();
  BuildPublication();
}

void ModalModel::BuildTensionWeights() {
  // the inertia term of the balance, -t_0 . (int mu r'' + m a_cg,rel) = -P . q'', with
  // P_j = t_0 . (int mu Phi_j + m Phi_j(L)) (+ m t_0 . (e_r x d_cg) for the rotations), and
  // q'' = M^-1 R: -P . q'' = -rho . R, rho = M^-1 P, whose load terms are the loads weighted by
  // the field G = sum_j rho_j Phi_j, and whose elastic term is (K_el^T rho) . q
  const SteadyStateParams& sp = params_.steady;
  const double mu = sp.linear_density;
  const double m = sp.drogue.mass;
  std::array<Vec3, kMaxQuadraturePoints> field{};
  for (int i = 0; i < n_quad_; ++i) field[static_cast<std::size_t>(i)] = mu * tangent_root0_;
  CoordinateVector p(n_);
  ProjectLoads(field.data(), m * tangent_root0_, p.data());
  const Vec3 d_cg = -sp.drogue.cg_offset * axis0_;
  for (int r = 0; r < 2; ++r) {
    p(n_ - 2 + r) = m * tangent_root0_.dot(e_rot_[static_cast<std::size_t>(r)].cross(d_cg));
  }
  const CoordinateVector rho = mass_inverse_ * p;
  ModalShape g;
  const CoordinateVector zero = CoordinateVector::Zero(n_);
  Shape(zero.data(), rho.data(), g, false);
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    tension_weight_point_[k] = tangent_root0_ - g.r_dot[k];
  }
  tension_weight_end_ = tangent_root0_ - g.x0_dot;
  tension_weight_moment_ = rho(n_ - 2) * e_rot_[0] + rho(n_ - 1) * e_rot_[1];
  tension_weight_q_ = k_elastic_.transpose() * rho;
}

double ModalModel::RootTension(const ModalShape& shape, const double* q,
                               const ModalLoadsInput& in) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const double mu = sp.linear_density;
  const double m = sp.drogue.mass;
  std::array<Vec3, kMaxQuadraturePoints> f{};
  DrogueAeroLoads basket;
  PointAeroLoads(shape, in, f, basket);
  double sum = 0.0;
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 a = FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, shape.r[k], shape.r_dot[k]);
    sum += w_ds_(i) * tension_weight_point_[k].dot(f[k] - rest_aero_point_[k] - mu * a);
  }
  const Vec3 d_cg = -sp.drogue.cg_offset * shape.axis_D;
  const Vec3 a_cg =
      FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, shape.x0 + d_cg, shape.x0_dot);
  const Vec3 frame_force = -m * a_cg + in.contact_force_A;
  const Vec3 frame_moment = d_cg.cross(-m * a_cg) + in.contact_point_A.cross(in.contact_force_A);
  sum += tension_weight_end_.dot(basket.force - rest_basket_.force + frame_force);
  sum -= tension_weight_moment_.dot(basket.moment_x0 - rest_basket_.moment_x0 + frame_moment);
  sum += tension_weight_q_.dot(Eigen::Map<const Eigen::VectorXd>(q, n_));
  return tension_root0_ + sum;
}

double ModalModel::CurvatureComponent(int d, double s) const noexcept {
  const SteadyAt st = Interpolate(s);
  return st.kappa.dot(d == 1 ? st.n : st.b);
}

void ModalModel::BuildCompanions() {
  const auto& samples = steady_.samples;
  const int last = static_cast<int>(samples.size()) - 1;
  const double h = length_ / last;
  // three-point Gauss-Legendre on each steady interval: kappa is linear there, B smooth
  constexpr int kIntervalPoints = 3;
  const QuadratureRule unit = GaussLegendre(kIntervalPoints, 0.0, 1.0);
  for (int d = 1; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    cu_[dd] = SampleMatrix::Zero(n_quad_, nd);
    kappa_d_[dd] = PointVector::Zero(n_quad_);
    cu_end_[dd] = ModalVector::Zero(nd);
    companion_table_[dd].assign(TableIndex(last + 1, nd, 0), 0.0);
    if (!params_.inextensional_companions) continue;
    std::vector<double>& table = companion_table_[dd];
    for (int j = 0; j < last; ++j) {
      for (int k = 0; k < nd; ++k) {
        table[TableIndex(j + 1, nd, k)] = table[TableIndex(j, nd, k)];
      }
      for (int g = 0; g < kIntervalPoints; ++g) {
        const double sg = (j + unit.nodes(g)) * h;
        const double weight = h * unit.weights(g) * CurvatureComponent(d, sg);
        for (int k = 0; k < nd; ++k) {
          table[TableIndex(j + 1, nd, k)] += weight * bases_[dd].Evaluate(k, sg / length_).b;
        }
      }
    }
    for (int i = 0; i < n_quad_; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      // U' = (kappa . e_d) B at the points, from the kappa the kinematics uses
      kappa_d_[dd](i) = kappa_[ii].dot(Direction(d, ii));
      for (int k = 0; k < nd; ++k) cu_[dd](i, k) = Companion(d, k, s_(i));
    }
    for (int k = 0; k < nd; ++k) {
      cu_end_[dd](k) = table[TableIndex(last, nd, k)];
    }
  }
}

double ModalModel::Companion(int direction, int k, double s) const noexcept {
  if (direction < 1 || direction > 2 || !params_.inextensional_companions) return 0.0;
  const auto dd = static_cast<std::size_t>(direction);
  const int nd = n_dir_[dd];
  if (k < 0 || k >= nd) return 0.0;
  const int last = static_cast<int>(steady_.samples.size()) - 1;
  const double h = length_ / last;
  const double x = std::clamp(s / h, 0.0, static_cast<double>(last));
  const int j = std::min(static_cast<int>(x), last - 1);
  double u = companion_table_[dd][TableIndex(j, nd, k)];
  // the rest of the interval [s_j, s] by three-point Gauss-Legendre (nodes and weights on [0, 1])
  constexpr std::array<double, 3> kNodes = {0.1127016653792583, 0.5, 0.8872983346207417};
  constexpr std::array<double, 3> kWeights = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  const double a = j * h;
  const double span = x * h - a;
  if (span > 0.0) {
    for (std::size_t g = 0; g < kNodes.size(); ++g) {
      const double sg = a + kNodes[g] * span;
      u += span * kWeights[g] * CurvatureComponent(direction, sg) *
           bases_[dd].Evaluate(k, sg / length_).b;
    }
  }
  return u;
}

void ModalModel::BuildMass() {
  const SteadyStateParams& sp = params_.steady;
  const double mu = sp.linear_density;
  const double m = sp.drogue.mass;
  const int total = n_ - 2;
  mass_ = Eigen::MatrixXd::Zero(n_, n_);
  const Vec3 d_cg = -sp.drogue.cg_offset * axis0_;  // CG from the coupling point
  std::array<Vec3, kMaxQuadraturePoints> field{};
  CoordinateVector column(n_);
  CoordinateVector unit = CoordinateVector::Zero(n_);
  ModalShape shape;
  const CoordinateVector zero = CoordinateVector::Zero(n_);
  for (int j = 0; j < total; ++j) {
    // trial function j at the points and the end: the velocity field of q dot = e_j
    unit(j) = 1.0;
    Shape(zero.data(), unit.data(), shape, false);
    unit(j) = 0.0;
    for (int i = 0; i < n_quad_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      field[k] = mu * shape.r_dot[k];
    }
    ProjectLoads(field.data(), m * shape.x0_dot, column.data());
    mass_.col(j).head(total) = column.head(total);
    // coupling to the basket rotations: the CG moves with theta x d_cg
    for (int r = 0; r < 2; ++r) {
      const Vec3 arm = e_rot_[static_cast<std::size_t>(r)].cross(d_cg);
      mass_(total + r, j) = m * shape.x0_dot.dot(arm);
      mass_(j, total + r) = mass_(total + r, j);
    }
  }
  // inertia about the CG in A: D axes x = trim axis, z = first rotation axis, y = z x x
  const Mat3 inertia_A = BasketInertiaA(params_.inertia_cg_D, axis0_);
  for (int i = 0; i < 2; ++i) {
    const Vec3 arm_i = e_rot_[static_cast<std::size_t>(i)].cross(d_cg);
    for (int k = 0; k < 2; ++k) {
      const Vec3 arm_k = e_rot_[static_cast<std::size_t>(k)].cross(d_cg);
      mass_(total + i, total + k) =
          e_rot_[static_cast<std::size_t>(i)].dot(inertia_A * e_rot_[static_cast<std::size_t>(k)]) +
          m * arm_i.dot(arm_k);
    }
  }
  // the projections sum the same products in different orders: symmetric to rounding
  mass_ = 0.5 * (mass_ + mass_.transpose()).eval();
}

Eigen::MatrixXd ModalModel::FirstOrderMatrix() const {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * Eigen::Index{n_}, 2 * Eigen::Index{n_});
  a.topRightCorner(n_, n_).setIdentity();
  a.bottomLeftCorner(n_, n_) = -mass_inverse_ * stiffness_;
  a.bottomRightCorner(n_, n_) = -mass_inverse_ * damping_;
  return a;
}

void ModalModel::Shape(const double* q, const double* q_dot, ModalShape& out,
                       bool with_bending) const noexcept {
  std::array<PointVector, 3> a, da, dda, av;
  out.x0 = steady_.p_drogue_A;
  out.x0_dot.setZero();
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    const Eigen::Map<const Eigen::VectorXd> qd(q + offset_[dd], nd);
    const Eigen::Map<const Eigen::VectorXd> vd(q_dot + offset_[dd], nd);
    a[dd].noalias() = b_[dd].leftCols(nd) * qd;
    da[dd].noalias() = db_[dd].leftCols(nd) * qd;
    if (with_bending) {
      dda[dd].noalias() = ddb_[dd].leftCols(nd) * qd;
    } else {
      dda[dd].setZero(n_quad_);
    }
    av[dd].noalias() = b_[dd].leftCols(nd) * vd;
    out.x0 += b_end_[dd].head(nd).dot(qd) * e_end_[dd];
    out.x0_dot += b_end_[dd].head(nd).dot(vd) * e_end_[dd];
  }
  if (params_.inextensional_companions) {
    // the companions' tangential motion U and its slope U' = (kappa . e_d) B
    for (int d = 1; d < 3; ++d) {
      const auto dd = static_cast<std::size_t>(d);
      const int nd = n_dir_[dd];
      const Eigen::Map<const Eigen::VectorXd> qd(q + offset_[dd], nd);
      const Eigen::Map<const Eigen::VectorXd> vd(q_dot + offset_[dd], nd);
      a[0].noalias() += cu_[dd].leftCols(nd) * qd;
      da[0] += kappa_d_[dd].cwiseProduct(a[dd]);
      av[0].noalias() += cu_[dd].leftCols(nd) * vd;
      out.x0 += cu_end_[dd].head(nd).dot(qd) * e_end_[0];
      out.x0_dot += cu_end_[dd].head(nd).dot(vd) * e_end_[0];
    }
  }
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    Vec3 r = r0_[k];
    Vec3 dr = stretch0_(i) * e_t_[k];
    Vec3 d2r = stretch0_(i) * kappa_[k];
    Vec3 r_dot = Vec3::Zero();
    for (int d = 0; d < 3; ++d) {
      const auto dd = static_cast<std::size_t>(d);
      const Vec3& e = Direction(d, k);
      // e' along s: t' = kappa; n' = -(kappa . n) t; b' = -(kappa . b) t (parallel transport)
      const Vec3 de = d == 0 ? kappa_[k] : Vec3(-kappa_[k].dot(e) * e_t_[k]);
      r += a[dd](i) * e;
      dr += da[dd](i) * e + a[dd](i) * de;
      d2r += dda[dd](i) * e;
      r_dot += av[dd](i) * e;
    }
    out.r[k] = r;
    out.dr_ds[k] = dr;
    out.d2r[k] = d2r;
    out.r_dot[k] = r_dot;
  }
  const int nr = n_ - 2;
  const Vec3 theta = q[nr] * e_rot_[0] + q[nr + 1] * e_rot_[1];
  out.axis_D = RotateByVector(theta, axis0_);
  out.omega_D = q_dot[nr] * e_rot_[0] + q_dot[nr + 1] * e_rot_[1];
}

void ModalModel::Project(const std::array<PointVector, 3>& value,
                         const std::array<PointVector, 3>* slope, const std::array<double, 3>& end,
                         double* q_out) const noexcept {
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    Eigen::Map<Eigen::VectorXd> out(q_out + offset_[dd], nd);
    out.noalias() = b_[dd].leftCols(nd).transpose() * value[dd];
    if (slope != nullptr) out.noalias() += db_[dd].leftCols(nd).transpose() * (*slope)[dd];
    out += end[dd] * b_end_[dd].head(nd);
    if (d > 0 && params_.inextensional_companions) {
      // the companion moves along e_t with U and strains along it with U' = (kappa . e_d) B
      out.noalias() += cu_[dd].leftCols(nd).transpose() * value[0];
      if (slope != nullptr) {
        out.noalias() += b_[dd].leftCols(nd).transpose() * kappa_d_[dd].cwiseProduct((*slope)[0]);
      }
      out += end[0] * cu_end_[dd].head(nd);
    }
  }
}

void ModalModel::ProjectLoads(const Vec3* point_A, const Vec3& end_A,
                              double* q_out) const noexcept {
  std::array<PointVector, 3> value;
  std::array<double, 3> end{};
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    value[dd].resize(n_quad_);
    for (int i = 0; i < n_quad_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      value[dd](i) = w_ds_(i) * Direction(d, k).dot(point_A[k]);
    }
    end[dd] = e_end_[dd].dot(end_A);
  }
  Project(value, nullptr, end, q_out);
  q_out[n_ - 2] = 0.0;
  q_out[n_ - 1] = 0.0;
}

void ModalModel::ElasticForces(const ModalShape& shape, double* q_out) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const double ea = sp.axial_stiffness;
  const double ei = params_.bending_stiffness;
  const Vec3 g_A = sp.gravity * sp.gravity_direction_A;
  std::array<PointVector, 3> across, along;
  PointVector bend(n_quad_);
  std::array<double, 3> end{};
  std::array<Vec3, kMaxQuadraturePoints> force{};
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double stretch = shape.dr_ds[k].norm();
    force[k] = ea * (stretch - 1.0) / stretch * shape.dr_ds[k];
  }
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    across[dd].resize(n_quad_);
    along[dd].resize(n_quad_);
    for (int i = 0; i < n_quad_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3& e = Direction(d, k);
      const Vec3 de = d == 0 ? kappa_[k] : Vec3(-kappa_[k].dot(e) * e_t_[k]);
      along[dd](i) = -w_ds_(i) * e.dot(force[k]);
      across[dd](i) = w_ds_(i) * (-de.dot(force[k]) + sp.linear_density * e.dot(g_A));
    }
    // basket weight, carried by the coupling point
    end[dd] = sp.drogue.mass * e_end_[dd].dot(g_A);
  }
  Project(across, &along, end, q_out);
  // bending: r'' of the bare functions (the companions' part is of the neglected frame order)
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    for (int i = 0; i < n_quad_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      bend(i) = -w_ds_(i) * ei * Direction(d, k).dot(shape.d2r[k]);
    }
    Eigen::Map<Eigen::VectorXd>(q_out + offset_[dd], nd).noalias() +=
        ddb_[dd].leftCols(nd).transpose() * bend;
  }
  // weight moment about the coupling point for the two rotations
  const Vec3 d_cg = -sp.drogue.cg_offset * shape.axis_D;
  const Vec3 weight_moment = d_cg.cross(sp.drogue.mass * g_A);
  q_out[n_ - 2] = e_rot_[0].dot(weight_moment);
  q_out[n_ - 1] = e_rot_[1].dot(weight_moment);
}

void ModalModel::PointAeroLoads(const ModalShape& shape, const ModalLoadsInput& in,
                                std::array<Vec3, kMaxQuadraturePoints>& f,
                                DrogueAeroLoads& basket) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const HoseAir air{in.density, sp.air.viscosity};
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // air relative to the element: the element moves with the turning frame and relative to it
    const Vec3 v_rel = in.air_A[k] - in.w_A.cross(shape.r[k]) - shape.r_dot[k];
    const double stretch = shape.dr_ds[k].norm();
    f[k] = stretch * HoseAeroLoad(sp.hose_aero, air, v_rel, shape.dr_ds[k] / stretch, s_(i));
  }
  // the basket's relative wind at its canopy, aft of the coupling point: its rotation moves the
  // canopy through the air (the quasi-steady pitch and yaw damping of a shuttlecock)
  basket = BasketCanopyAero(sp.drogue, params_.canopy_offset, in.density, in.air_basket_A, in.w_A,
                            {shape.x0, shape.x0_dot, shape.axis_D, shape.omega_D});
}

void ModalModel::AeroForces(const ModalShape& shape, const ModalLoadsInput& in,
                            double* q_out) const noexcept {
  std::array<Vec3, kMaxQuadraturePoints> f{};
  DrogueAeroLoads basket;
  PointAeroLoads(shape, in, f, basket);
  ProjectLoads(f.data(), basket.force, q_out);
  q_out[n_ - 2] = e_rot_[0].dot(basket.moment_x0);
  q_out[n_ - 1] = e_rot_[1].dot(basket.moment_x0);
}

void ModalModel::FrameAndContactForces(const ModalShape& shape, const ModalLoadsInput& in,
                                       double* q_out) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const double mu = sp.linear_density;
  const double m = sp.drogue.mass;
  // acceleration of a point fixed in the turning frame A, plus Coriolis of the motion in it
  std::array<Vec3, kMaxQuadraturePoints> load{};
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    load[k] = -mu * FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, shape.r[k], shape.r_dot[k]);
  }
  const Vec3 d_cg = -sp.drogue.cg_offset * shape.axis_D;
  const Vec3 a_cg =
      FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, shape.x0 + d_cg, shape.x0_dot);
  const Vec3 basket_force = -m * a_cg + in.contact_force_A;
  const Vec3 basket_moment = d_cg.cross(-m * a_cg) + in.contact_point_A.cross(in.contact_force_A);
  ProjectLoads(load.data(), basket_force, q_out);
  q_out[n_ - 2] = e_rot_[0].dot(basket_moment);
  q_out[n_ - 1] = e_rot_[1].dot(basket_moment);
}

void ModalModel::Accelerations(const double* q, const double* q_dot, const ModalLoadsInput& in,
                               ModalShape& shape, std::array<Vec3, kMaxQuadraturePoints>& f,
                               DrogueAeroLoads& basket, double* q_ddot) const noexcept {
  Shape(q, q_dot, shape, false);
  PointAeroLoads(shape, in, f, basket);
  CoordinateVector aero(n_), frame(n_);
  ProjectLoads(f.data(), basket.force, aero.data());
  aero(n_ - 2) = e_rot_[0].dot(basket.moment_x0);
  aero(n_ - 1) = e_rot_[1].dot(basket.moment_x0);
  FrameAndContactForces(shape, in, frame.data());
  const Eigen::Map<const Eigen::VectorXd> qv(q, n_);
  CoordinateVector rhs = aero - q_aero0_ + frame;
  rhs.noalias() -= k_elastic_ * qv;
  Eigen::Map<Eigen::VectorXd> acc(q_ddot, n_);
  acc.noalias() = mass_inverse_ * rhs;
}

double ModalModel::AccelerationsAndRootTension(const double* q, const double* q_dot,
                                               const ModalLoadsInput& in, ModalShape& scratch,
                                               double* q_ddot) const noexcept {
  std::array<Vec3, kMaxQuadraturePoints> f{};
  DrogueAeroLoads basket;
  Accelerations(q, q_dot, in, scratch, f, basket, q_ddot);
  std::array<Vec3, kMaxQuadraturePoints> point{};
  Vec3 end = Vec3::Zero();
  BalanceLoads(scratch, f, basket, q_ddot, in, point, end);
  Vec3 sum = end;
  for (int i = 0; i < n_quad_; ++i) sum += w_ds_(i) * point[static_cast<std::size_t>(i)];
  return tension_root0_ + tangent_root0_.dot(sum);
}

LeastTensionEstimate ModalModel::LeastTension(const double* q, const double* q_dot,
                                              const ModalLoadsInput& in,
                                              ModalShape& scratch) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const double mu = sp.linear_density;
  const double m = sp.drogue.mass;
  CoordinateVector q_ddot(n_);
  std::array<Vec3, kMaxQuadraturePoints> f{};
  DrogueAeroLoads basket;
  Accelerations(q, q_dot, in, scratch, f, basket, q_ddot.data());
  std::array<Vec3, kMaxQuadraturePoints> point{};
  Vec3 end = Vec3::Zero();
  BalanceLoads(scratch, f, basket, q_ddot.data(), in, point, end);
  // the slopes of the velocity and acceleration fields: the shapes of q dot and q'' as positions
  ModalShape rate, accel;
  const CoordinateVector zero = CoordinateVector::Zero(n_);
  Shape(q_dot, zero.data(), rate, false);
  Shape(q_ddot.data(), zero.data(), accel, false);
  // the shortening's acceleration at the points, by the midpoint sum along the ordered points
  std::array<double, kMaxQuadraturePoints> inward{};
  double sum = 0.0;
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3& t0 = e_t_[k];
    const Vec3 slope0 = stretch0_(i) * t0;
    const auto across = [&t0](const Vec3& v) -> Vec3 { return v - t0.dot(v) * t0; };
    const Vec3 slope = across(scratch.dr_ds[k] - slope0);
    const Vec3 slope_rate = across(rate.dr_ds[k] - slope0);
    const Vec3 slope_acceleration = across(accel.dr_ds[k] - slope0);
    const double density = slope_rate.squaredNorm() + slope.dot(slope_acceleration);
    inward[k] = sum + 0.5 * w_ds_(i) * density;
    sum += w_ds_(i) * density;
  }
  // T' = t . (mu a - f) along the displaced tangent t, from the basket's pull t(L) . F(L)
  // inwards, each load on its own point's tangent; taken as T_0 plus the departure from rest (so
  // that the rest state gives T_0 at every point, not its midpoint sum)
  const auto tangent = [&scratch](std::size_t k) -> Vec3 {
    const double norm = scratch.dr_ds[k].norm();
    return norm > 0.0 ? Vec3(scratch.dr_ds[k] / norm) : Vec3::Zero();
  };
  const std::size_t last = static_cast<std::size_t>(n_quad_ - 1);
  const Vec3 t_end = tangent(last);
  double beyond = t_end.dot(end + m * sum * e_end_[0]) + (t_end - e_t_[last]).dot(rest_end_load_);
  LeastTensionEstimate least;
  least.share = std::numeric_limits<double>::infinity();
  for (int i = n_quad_ - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 t = tangent(k);
    const double load =
        t.dot(point[k] + mu * inward[k] * e_t_[k]) + (t - e_t_[k]).dot(rest_point_loads_[k]);
    const double tension = tension0_(i) + beyond + 0.5 * w_ds_(i) * load;
    beyond += w_ds_(i) * load;
    const double share = tension / tension0_(i);
    if (i == n_quad_ - 1 || tension < least.tension_N) least.tension_N = tension;
    if (share < least.share) {
      least.share = share;
      least.s_m = s_(i);
    }
  }
  return least;
}

void ModalModel::BalanceLoads(const ModalShape& shape,
                              const std::array<Vec3, kMaxQuadraturePoints>& f,
                              const DrogueAeroLoads& basket, const double* q_ddot,
                              const ModalLoadsInput& in,
                              std::array<Vec3, kMaxQuadraturePoints>& point,
                              Vec3& end) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const double mu = sp.linear_density;
  const double m = sp.drogue.mass;
  const Vec3 g_A = sp.gravity * sp.gravity_direction_A;
  // the relative accelerations r'' = sum_j q''_j Phi_j: the velocity field of q dot = q''
  ModalShape accel;
  const CoordinateVector zero = CoordinateVector::Zero(n_);
  Shape(zero.data(), q_ddot, accel, false);
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 a = FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, shape.r[k], shape.r_dot[k]) +
                   accel.r_dot[k];
    point[k] = f[k] + mu * (g_A - a) - rest_point_loads_[k];
  }
  const Vec3 d_cg = -sp.drogue.cg_offset * shape.axis_D;
  const Vec3 theta_ddot = q_ddot[n_ - 2] * e_rot_[0] + q_ddot[n_ - 1] * e_rot_[1];
  const Vec3 a_cg =
      FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, shape.x0 + d_cg, shape.x0_dot) +
      accel.x0_dot + theta_ddot.cross(d_cg);
  end = basket.force + m * (g_A - a_cg) + in.contact_force_A - rest_end_load_;
}

void ModalModel::TensionAlong(const double* q, const double* q_dot, const double* q_ddot,
                              const ModalLoadsInput& in, const double* s, int count,
                              double* tension, ModalShape& scratch) const noexcept {
  Shape(q, q_dot, scratch, false);
  std::array<Vec3, kMaxQuadraturePoints> f{};
  DrogueAeroLoads basket;
  PointAeroLoads(scratch, in, f, basket);
  std::array<Vec3, kMaxQuadraturePoints> point{};
  Vec3 end = Vec3::Zero();
  BalanceLoads(scratch, f, basket, q_ddot, in, point, end);
  // Legendre coefficients of the load field on x = 2 s / L - 1 (exact for degree < n_quad):
  // g(x) = sum_m a_m P_m(x), a_m = (2m + 1)/2 sum_i w_i g_i P_m(x_i), and
  // int_x^1 P_0 = 1 - x, int_x^1 P_m = (P_{m-1}(x) - P_{m+1}(x)) / (2m + 1)
  std::array<Vec3, kMaxQuadraturePoints> coefficient{};
  for (int mth = 0; mth < n_quad_; ++mth) coefficient[static_cast<std::size_t>(mth)].setZero();
  std::array<double, kMaxQuadraturePoints + 2> p{};
  auto legendre = [&](double x, int top) {
    // P_0 .. P_top at x by the three-term recurrence
    p[0] = 1.0;
    p[1] = x;
    for (int mth = 1; mth < top; ++mth) {
      const auto mm = static_cast<std::size_t>(mth);
      p[mm + 1] = ((2 * mth + 1) * x * p[mm] - mth * p[mm - 1]) / (mth + 1);
    }
  };
  for (int i = 0; i < n_quad_; ++i) {
    legendre(2.0 * s_(i) / length_ - 1.0, n_quad_);
    const double wi = 2.0 * w_ds_(i) / length_;  // weight on [-1, 1]
    for (int mth = 0; mth < n_quad_; ++mth) {
      const auto mm = static_cast<std::size_t>(mth);
      coefficient[mm] += (0.5 * (2 * mth + 1) * wi * p[mm]) * point[static_cast<std::size_t>(i)];
    }
  }
  for (int c = 0; c < count; ++c) {
    const double sc = std::clamp(s[c], 0.0, length_);
    const double x = 2.0 * sc / length_ - 1.0;
    legendre(x, n_quad_ + 1);
    Vec3 beyond = (1.0 - x) * coefficient[0];
    for (int mth = 1; mth < n_quad_; ++mth) {
      const auto mm = static_cast<std::size_t>(mth);
      beyond += (p[mm - 1] - p[mm + 1]) / (2 * mth + 1) * coefficient[mm];
    }
    const SteadyAt st = Interpolate(sc);
    tension[c] = st.tension + st.t.dot(end + 0.5 * length_ * beyond);
  }
}

void ModalModel::Remainder(const double* q, const double* q_dot, const ModalLoadsInput& in,
                           ModalShape& scratch, double* r_out) const noexcept {
  Shape(q, q_dot, scratch, false);
  CoordinateVector aero(n_);
  AeroForces(scratch, in, aero.data());
  const Eigen::Map<const Eigen::VectorXd> qv(q, n_);
  const Eigen::Map<const Eigen::VectorXd> vv(q_dot, n_);
  Eigen::Map<Eigen::VectorXd> out(r_out, n_);
  out = aero - q_aero0_ + in.frame_forces.head(n_);
  out.noalias() += k_aero_ * qv;
  out.noalias() += damping_ * vv;
}

void ModalModel::ProjectTranslation(const Vec3* field_A, const Vec3& end_A,
                                    double* q_out) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const int nt = n_ - 2;
  std::array<Vec3, kMaxQuadraturePoints> weighted{};
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    weighted[k] = sp.linear_density * field_A[k];
  }
  CoordinateVector rhs(n_);
  ProjectLoads(weighted.data(), sp.drogue.mass * end_A, rhs.data());
  Eigen::Map<Eigen::VectorXd>(q_out, nt).noalias() = projection_inverse_ * rhs.head(nt);
}

void ModalModel::AdoptCoordinates(const ModalModel& previous, const double* q_prev,
                                  const double* v_prev, double* q_out, double* v_out,
                                  ModalShape& scratch, double* fit_out) const noexcept {
  // a length counts as the same up to round-off of its arithmetic
  constexpr double kSameLengthRel = 1e-9;
  const int nt = n_ - 2;
  if (fit_out != nullptr) std::fill(fit_out, fit_out + 2 * std::ptrdiff_t{n_}, 0.0);
  previous.Shape(q_prev, v_prev, scratch, false);
  const Vec3 axis_prev = scratch.axis_D;
  const Vec3 omega_prev = scratch.omega_D;
  if (std::abs(previous.length_ - length_) <= kSameLengthRel * length_) {
    // the previous hose at this model's quadrature points: its own points when they coincide
    // (same length and rule), otherwise evaluated there
    std::array<Vec3, kMaxQuadraturePoints> position{}, velocity{};
    const bool same_points =
        previous.n_quad_ == n_quad_ && (previous.s_.array() == s_.array()).all();
    for (int i = 0; i < n_quad_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (same_points) {
        position[k] = scratch.r[k] - r0_[k];
        velocity[k] = scratch.r_dot[k];
      } else {
        position[k] = previous.PointAt(q_prev, s_(i)) - r0_[k];
        velocity[k] = previous.PointAt(v_prev, s_(i)) - previous.SteadyPoint(s_(i));
      }
    }
    ProjectTranslation(position.data(), scratch.x0 - steady_.p_drogue_A, q_out);
    ProjectTranslation(velocity.data(), scratch.x0_dot, v_out);
    if (same_points) {
      // the axial residue: the projection fits positions, whose axial part is 1e-4 m of a strain
      // that carries EA (100 N per 1e-5 at EA = 1e7 N); the axial coordinates are corrected so
      // that the strain and its rate at the points are those of the previous hose (one
      // Gauss-Newton step: the strain is linear in c_t but for second-order terms)
      PointVector strain_prev(n_quad_), rate_prev(n_quad_), strain(n_quad_), rate(n_quad_);
      previous.Strains(q_prev, v_prev, scratch, strain_prev, rate_prev);
      Strains(q_out, v_out, scratch, strain, rate);
      const int na = n_dir_[0];
      strain_prev -= strain;
      rate_prev -= rate;
      CoordinateVector fit_q = strain_fit_ * strain_prev;
      CoordinateVector fit_v = strain_fit_ * rate_prev;
      Eigen::Map<Eigen::VectorXd>(q_out + offset_[0], na) += fit_q;
      Eigen::Map<Eigen::VectorXd>(v_out + offset_[0], na) += fit_v;
      if (fit_out != nullptr) {
        Eigen::Map<Eigen::VectorXd>(fit_out + offset_[0], na) = fit_q;
        Eigen::Map<Eigen::VectorXd>(fit_out + n_ + offset_[0], na) = fit_v;
      }
    }
  } else {
    std::copy(q_prev, q_prev + nt, q_out);
    std::copy(v_prev, v_prev + nt, v_out);
  }
  // basket: the rotation taking this trim axis onto the previous basket axis is normal to the
  // trim axis, so it lies in the span of the two rotation axes
  const Vec3 turn = axis0_.cross(axis_prev);
  const double sine = turn.norm();
  const Vec3 theta =
      sine > 0.0 ? Vec3(std::atan2(sine, axis0_.dot(axis_prev)) / sine * turn) : Vec3::Zero();
  q_out[nt] = theta.dot(e_rot_[0]);
  q_out[nt + 1] = theta.dot(e_rot_[1]);
  v_out[nt] = omega_prev.dot(e_rot_[0]);
  v_out[nt + 1] = omega_prev.dot(e_rot_[1]);
}

void ModalModel::Strains(const double* q, const double* v, ModalShape& scratch, PointVector& strain,
                         PointVector& rate) const noexcept {
  // the linear model's strain t_0 . r' - 1 (its elastic force is K q, linear about the steady
  // state): the second-order strain of a transverse displacement, |r'| - t_0 . r', is no force
  // of it, and carried into another model's axial coordinates it would become a real extension
  Shape(q, v, scratch, false);
  for (int i = 0; i < n_quad_; ++i) {
    strain(i) =
        e_t_[static_cast<std::size_t>(i)].dot(scratch.dr_ds[static_cast<std::size_t>(i)]) - 1.0;
  }
  // r' is affine in q: the rate's r' is that of v taken as coordinates, less the steady r'
  Shape(v, v, scratch, false);
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    rate(i) = e_t_[k].dot(scratch.dr_ds[k]) - stretch0_(i);
  }
}

double ModalModel::BasisValue(int direction, int k, double u) const noexcept {
  return bases_[static_cast<std::size_t>(direction)].Evaluate(k, u).b;
}

Vec3 ModalModel::FrameVector(int direction, double s) const noexcept {
  const SteadyAt st = Interpolate(s);
  return direction == 0 ? st.t : (direction == 1 ? st.n : st.b);
}

Vec3 ModalModel::SteadyPoint(double s) const noexcept { return Interpolate(s).r; }

Vec3 ModalModel::PointAt(const double* q, double s) const noexcept {
  const SteadyAt st = Interpolate(s);
  Vec3 p = st.r;
  const double u = std::clamp(s / length_, 0.0, 1.0);
  const std::array<Vec3, 3> e = {st.t, st.n, st.b};
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    double amplitude = 0.0;
    double tangential = 0.0;  // the companions' motion along the tangent
    for (int k = 0; k < n_dir_[dd]; ++k) {
      const double c = q[offset_[dd] + k];
      amplitude += c * bases_[dd].Evaluate(k, u).b;
      if (d > 0 && params_.inextensional_companions) tangential += c * Companion(d, k, s);
    }
    p += amplitude * e[dd] + tangential * st.t;
  }
  return p;
}

void ModalModel::BuildPublication() {
  // min int mu (sum_l g_l B_t,l - U)^2 ds subject to sum_l g_l B_t,l(1) = U(L): the KKT system
  // [H b1; b1^T 0] [g; lambda] = [r; U(L)], H = int mu B_t B_t^T, r = int mu B_t U
  const double mu = params_.steady.linear_density;
  const int nt = n_dir_[0];
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(nt + 1, nt + 1);
  for (int i = 0; i < n_quad_; ++i) {
    const Eigen::VectorXd bi = b_[0].row(i).head(nt).transpose();
    kkt.topLeftCorner(nt, nt) += w_ds_(i) * mu * bi * bi.transpose();
  }
  kkt.block(0, nt, nt, 1) = b_end_[0].head(nt);
  kkt.block(nt, 0, 1, nt) = b_end_[0].head(nt).transpose();
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
  for (int d = 1; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    publish_[dd] = Eigen::MatrixXd::Zero(nt, nd);
    if (!params_.inextensional_companions) continue;
    for (int k = 0; k < nd; ++k) {
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nt + 1);
      for (int i = 0; i < n_quad_; ++i) {
        rhs.head(nt) += (w_ds_(i) * mu * cu_[dd](i, k)) * b_[0].row(i).head(nt).transpose();
      }
      rhs(nt) = cu_end_[dd](k);
      publish_[dd].col(k) = lu.solve(rhs).head(nt);
    }
  }
}

void ModalModel::PublishedCoefficients(const double* q, double* c_out) const noexcept {
  const int nt = n_ - 2;
  std::copy(q, q + nt, c_out);
  Eigen::Map<Eigen::VectorXd> tangent(c_out, n_dir_[0]);
  for (int d = 1; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const Eigen::Map<const Eigen::VectorXd> qd(q + offset_[dd], n_dir_[dd]);
    tangent.noalias() += publish_[dd] * qd;
  }
}

}  // namespace aar
