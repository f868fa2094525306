#include "core/hose/modal_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "core/common/units.hpp"
#include "core/drogue/basket_body.hpp"
#include "core/hose/normal_mode_basis.hpp"

namespace aar {

ModalModel::SteadyAt ModalModel::Interpolate(double s) const noexcept {
  const auto& samples = steady_.samples;
  const int last = static_cast<int>(samples.size()) - 1;
  const double h = length_ / last;
  const double x = std::clamp(s / h, 0.0, static_cast<double>(last));
  const int j = std::min(static_cast<int>(x), last - 1);
  const double f = x - j;
  const SteadySample& a = samples[static_cast<std::size_t>(j)];
  const SteadySample& b = samples[static_cast<std::size_t>(j + 1)];
  SteadyAt out;
  out.r = (1.0 - f) * a.p_A + f * b.p_A;
  out.t = ((1.0 - f) * a.tangent_A + f * b.tangent_A).normalized();
  const Vec3 n_raw = (1.0 - f) * frame_n_[static_cast<std::size_t>(j)] +
                     f * frame_n_[static_cast<std::size_t>(j + 1)];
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
          f * samples[static_cast<std::size_t>(j + 1)].v_rel_A;
    }
    steady_input_.air_basket_A = samples.back().v_rel_A;
  }

  // mass: hose by quadrature, basket translation at the end, basket rotation about x0
  mass_ = Eigen::MatrixXd::Zero(n_, n_);
  const double mu = sp.linear_density;
  const double m = sp.drogue.mass;
  const Vec3 d_cg = -sp.drogue.cg_offset * axis0_;  // CG from the coupling point
  std::array<Vec3, 3> basis_end_dirs = e_end_;
  for (int d1 = 0; d1 < 3; ++d1) {
    for (int d2 = 0; d2 < 3; ++d2) {
      const auto a1 = static_cast<std::size_t>(d1);
      const auto a2 = static_cast<std::size_t>(d2);
      for (int j = 0; j < n_dir_[a1]; ++j) {
        for (int k = 0; k < n_dir_[a2]; ++k) {
          double hose = 0.0;
          if (d1 == d2) {
            for (int i = 0; i < n_quad_; ++i) hose += w_ds_(i) * mu * b_[a1](i, j) * b_[a2](i, k);
          }
          const double basket =
              m * b_end_[a1](j) * b_end_[a2](k) * basis_end_dirs[a1].dot(basis_end_dirs[a2]);
          mass_(offset_[a1] + j, offset_[a2] + k) = hose + basket;
        }
      }
    }
  }
  // inertia about the CG in A: D axes x = trim axis, z = first rotation axis, y = z x x
  const Mat3 inertia_A = BasketInertiaA(params.inertia_cg_D, axis0_);
  for (int i = 0; i < 2; ++i) {
    const Vec3 arm_i = e_rot_[static_cast<std::size_t>(i)].cross(d_cg);
    for (int d = 0; d < 3; ++d) {
      const auto a = static_cast<std::size_t>(d);
      for (int j = 0; j < n_dir_[a]; ++j) {
        const double c = m * b_end_[a](j) * e_end_[a].dot(arm_i);
        mass_(offset_[a] + j, total + i) = c;
        mass_(total + i, offset_[a] + j) = c;
      }
    }
    for (int k = 0; k < 2; ++k) {
      const Vec3 arm_k = e_rot_[static_cast<std::size_t>(k)].cross(d_cg);
      mass_(total + i, total + k) =
          e_rot_[static_cast<std::size_t>(i)].dot(inertia_A * e_rot_[static_cast<std::size_t>(k)]) +
          m * arm_i.dot(arm_k);
    }
  }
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
}

Eigen::MatrixXd ModalModel::FirstOrderMatrix() const {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n_, 2 * n_);
  a.topRightCorner(n_, n_).setIdentity();
  a.bottomLeftCorner(n_, n_) = -mass_inverse_ * stiffness_;
  a.bottomRightCorner(n_, n_) = -mass_inverse_ * damping_;
  return a;
}

void ModalModel::Shape(const double* q, const double* q_dot, ModalShape& out,
                       bool with_bending) const noexcept {
  PointVector a(n_quad_), da(n_quad_), dda(n_quad_), av(n_quad_);
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.r[k] = r0_[k];
    out.dr_ds[k] = stretch0_(i) * e_t_[k];
    out.d2r[k] = stretch0_(i) * kappa_[k];
    out.r_dot[k].setZero();
  }
  out.x0 = steady_.p_drogue_A;
  out.x0_dot.setZero();
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    const Eigen::Map<const Eigen::VectorXd> qd(q + offset_[dd], nd);
    const Eigen::Map<const Eigen::VectorXd> vd(q_dot + offset_[dd], nd);
    a.noalias() = b_[dd].leftCols(nd) * qd;
    da.noalias() = db_[dd].leftCols(nd) * qd;
    if (with_bending) {
      dda.noalias() = ddb_[dd].leftCols(nd) * qd;
    } else {
      dda.setZero();
    }
    av.noalias() = b_[dd].leftCols(nd) * vd;
    for (int i = 0; i < n_quad_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3& e = Direction(d, k);
      // e' along s: t' = kappa; n' = -(kappa . n) t; b' = -(kappa . b) t (parallel transport)
      const Vec3 de = d == 0 ? kappa_[k] : Vec3(-kappa_[k].dot(e) * e_t_[k]);
      out.r[k] += a(i) * e;
      out.dr_ds[k] += da(i) * e + a(i) * de;
      out.d2r[k] += dda(i) * e;
      out.r_dot[k] += av(i) * e;
    }
    out.x0 += b_end_[dd].head(nd).dot(qd) * e_end_[dd];
    out.x0_dot += b_end_[dd].head(nd).dot(vd) * e_end_[dd];
  }
  const int nr = n_ - 2;
  const Vec3 theta = q[nr] * e_rot_[0] + q[nr + 1] * e_rot_[1];
  out.axis_D = RotateByVector(theta, axis0_);
  out.omega_D = q_dot[nr] * e_rot_[0] + q_dot[nr + 1] * e_rot_[1];
}

void ModalModel::ElasticForces(const ModalShape& shape, double* q_out) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const double ea = sp.axial_stiffness;
  const double ei = params_.bending_stiffness;
  const Vec3 g_A = sp.gravity * sp.gravity_direction_A;
  PointVector along(n_quad_), across(n_quad_), bend(n_quad_);
  std::array<Vec3, kMaxQuadraturePoints> force{};
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double stretch = shape.dr_ds[k].norm();
    force[k] = ea * (stretch - 1.0) / stretch * shape.dr_ds[k];
  }
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    for (int i = 0; i < n_quad_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3& e = Direction(d, k);
      const Vec3 de = d == 0 ? kappa_[k] : Vec3(-kappa_[k].dot(e) * e_t_[k]);
      along(i) = -w_ds_(i) * e.dot(force[k]);
      across(i) = w_ds_(i) * (-de.dot(force[k]) + sp.linear_density * e.dot(g_A));
      bend(i) = -w_ds_(i) * ei * e.dot(shape.d2r[k]);
    }
    Eigen::Map<Eigen::VectorXd> out(q_out + offset_[dd], nd);
    out.noalias() = db_[dd].leftCols(nd).transpose() * along;
    out.noalias() += b_[dd].leftCols(nd).transpose() * across;
    out.noalias() += ddb_[dd].leftCols(nd).transpose() * bend;
    // basket weight, carried by the coupling point
    out += (sp.drogue.mass * e_end_[dd].dot(g_A)) * b_end_[dd].head(nd);
  }
  // weight moment about the coupling point for the two rotations
  const Vec3 d_cg = -sp.drogue.cg_offset * shape.axis_D;
  const Vec3 weight_moment = d_cg.cross(sp.drogue.mass * g_A);
  q_out[n_ - 2] = e_rot_[0].dot(weight_moment);
  q_out[n_ - 1] = e_rot_[1].dot(weight_moment);
}

void ModalModel::AeroForces(const ModalShape& shape, const ModalLoadsInput& in,
                            double* q_out) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const HoseAir air{in.density, sp.air.viscosity};
  PointVector load(n_quad_);
  std::array<Vec3, kMaxQuadraturePoints> f{};
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // air relative to the element: the element moves with the turning frame and relative to it
    const Vec3 v_rel = in.air_A[k] - in.w_A.cross(shape.r[k]) - shape.r_dot[k];
    const double stretch = shape.dr_ds[k].norm();
    f[k] = stretch * HoseAeroLoad(sp.hose_aero, air, v_rel, shape.dr_ds[k] / stretch, s_(i));
  }
  // the basket's relative wind at its canopy, aft of the coupling point: its rotation moves the
  // canopy through the air (the quasi-steady pitch and yaw damping of a shuttlecock)
  const DrogueAeroLoads basket =
      BasketCanopyAero(sp.drogue, params_.canopy_offset, in.density, in.air_basket_A, in.w_A,
                       {shape.x0, shape.x0_dot, shape.axis_D, shape.omega_D});
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    for (int i = 0; i < n_quad_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3& e = Direction(d, k);
      load(i) = w_ds_(i) * e.dot(f[k]);
    }
    Eigen::Map<Eigen::VectorXd> out(q_out + offset_[dd], nd);
    out.noalias() = b_[dd].leftCols(nd).transpose() * load;
    out += e_end_[dd].dot(basket.force) * b_end_[dd].head(nd);
  }
  q_out[n_ - 2] = e_rot_[0].dot(basket.moment_x0);
  q_out[n_ - 1] = e_rot_[1].dot(basket.moment_x0);
}

void ModalModel::FrameAndContactForces(const ModalShape& shape, const ModalLoadsInput& in,
                                       double* q_out) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const double mu = sp.linear_density;
  const double m = sp.drogue.mass;
  // acceleration of a point fixed in the turning frame A, plus Coriolis of the motion in it
  auto frame_acceleration = [&](const Vec3& r, const Vec3& r_dot) {
    return FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, r, r_dot);
  };
  PointVector load(n_quad_);
  const Vec3 d_cg = -sp.drogue.cg_offset * shape.axis_D;
  const Vec3 a_cg = frame_acceleration(shape.x0 + d_cg, shape.x0_dot);
  const Vec3 basket_force = -m * a_cg + in.contact_force_A;
  const Vec3 basket_moment = d_cg.cross(-m * a_cg) + in.contact_point_A.cross(in.contact_force_A);
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    for (int i = 0; i < n_quad_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3& e = Direction(d, k);
      load(i) = -w_ds_(i) * mu * e.dot(frame_acceleration(shape.r[k], shape.r_dot[k]));
    }
    Eigen::Map<Eigen::VectorXd> out(q_out + offset_[dd], nd);
    out.noalias() = b_[dd].leftCols(nd).transpose() * load;
    out += e_end_[dd].dot(basket_force) * b_end_[dd].head(nd);
  }
  q_out[n_ - 2] = e_rot_[0].dot(basket_moment);
  q_out[n_ - 1] = e_rot_[1].dot(basket_moment);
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
  CoordinateVector rhs(nt);
  PointVector load(n_quad_);
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    for (int i = 0; i < n_quad_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3& e = Direction(d, k);
      load(i) = w_ds_(i) * sp.linear_density * e.dot(field_A[k]);
    }
    Eigen::Map<Eigen::VectorXd> segment(rhs.data() + offset_[dd], nd);
    segment.noalias() = b_[dd].leftCols(nd).transpose() * load;
    segment += (sp.drogue.mass * e_end_[dd].dot(end_A)) * b_end_[dd].head(nd);
  }
  Eigen::Map<Eigen::VectorXd>(q_out, nt).noalias() = projection_inverse_ * rhs;
}

void ModalModel::AdoptCoordinates(const ModalModel& previous, const double* q_prev,
                                  const double* v_prev, double* q_out, double* v_out,
                                  ModalShape& scratch) const noexcept {
  // a length counts as the same up to round-off of its arithmetic
  constexpr double kSameLengthRel = 1e-9;
  const int nt = n_ - 2;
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
    for (int k = 0; k < n_dir_[dd]; ++k) {
      amplitude += q[offset_[dd] + k] * bases_[dd].Evaluate(k, u).b;
    }
    p += amplitude * e[dd];
  }
  return p;
}

double ModalModel::RootTension(const double* q) const noexcept {
  // linearised like the rest of the model: T = T_0 + EA t_0 . delta r'(0), with
  // delta r'(0) = sum_d (B_d'(0)/L q_d) e_d since every B_d(0) = 0. (EA (|r'| - 1) would add the
  // second-order strain theta^2/2 of a root slope theta, 2.8 kN at 0.075 rad.)
  const SteadyAt st = Interpolate(0.0);
  double axial_rate = 0.0;  // t_0 . delta r'(0): only the tangent functions contribute
  for (int k = 0; k < n_dir_[0]; ++k) {
    axial_rate += q[offset_[0] + k] * bases_[0].Evaluate(k, 0.0).d1 / length_;
  }
  return st.tension + params_.steady.axial_stiffness * axial_rate;
}

}  // namespace aar
