#include "core/hose/modal_remainder.hpp"

#include <cmath>

#include "core/drogue/basket_body.hpp"

namespace aar {
namespace {

/// The matrix of v x: Skew(v) u = v x u.
Mat3 Skew(const Vec3& v) noexcept {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

ModalRemainder::ModalRemainder(const ModalModel& model, bool single_precision)
    : n_(model.size()),
      n_quad_(model.points()),
      n_dir_(model.functions()),
      steady_params_(model.params().steady),
      canopy_offset_(model.params().canopy_offset),
      p_drogue_A_(model.steady().p_drogue_A),
      axis0_(model.trim_axis()),
      e_rot_(model.rotation_axes()),
      q_aero0_(model.steady_aero_forces()),
      k_aero_(model.aero_stiffness()),
      damping_(model.damping()),
      single_(single_precision) {
  companions_ = model.companions();
  s_.resize(n_quad_);
  w_ds_.resize(n_quad_);
  for (int c = 0; c < 3; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    r0_[cc].resize(n_quad_);
    dr0_[cc].resize(n_quad_);
    for (int d = 0; d < 3; ++d) {
      e_[static_cast<std::size_t>(d)][cc].resize(n_quad_);
      de_[static_cast<std::size_t>(d)][cc].resize(n_quad_);
    }
  }
  for (int i = 0; i < n_quad_; ++i) {
    s_(i) = model.ArcLength(i);
    w_ds_(i) = model.QuadratureWeight(i);
    const Vec3& t = model.QuadratureFrame(0, i);
    const Vec3& kappa = model.QuadratureCurvature(i);
    const Vec3 r0 = model.SteadyQuadraturePoint(i);
    const Vec3 dr0 = model.QuadratureStretch(i) * t;
    for (int d = 0; d < 3; ++d) {
      const Vec3& e = model.QuadratureFrame(d, i);
      // e' along s: t' = kappa; n' = -(kappa . n) t; b' = -(kappa . b) t (parallel transport)
      const Vec3 de = d == 0 ? kappa : Vec3(-kappa.dot(e) * t);
      for (int c = 0; c < 3; ++c) {
        const auto cc = static_cast<std::size_t>(c);
        e_[static_cast<std::size_t>(d)][cc](i) = e[c];
        de_[static_cast<std::size_t>(d)][cc](i) = de[c];
      }
    }
    for (int c = 0; c < 3; ++c) {
      r0_[static_cast<std::size_t>(c)](i) = r0[c];
      dr0_[static_cast<std::size_t>(c)](i) = dr0[c];
    }
  }
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    offset_[dd] = model.DirectionOffset(d);
    b_[dd] = model.QuadratureBasis(d).leftCols(n_dir_[dd]);
    db_[dd] = model.QuadratureBasisSlope(d).leftCols(n_dir_[dd]);
    b_end_[dd] = model.EndBasis(d).head(n_dir_[dd]);
    e_end_[dd] = model.EndFrame(d);
    if (d > 0) {
      cu_[dd] = model.QuadratureCompanion(d).leftCols(n_dir_[dd]);
      kappa_d_[dd] = model.QuadratureCompanionCurvature(d);
      cu_end_[dd] = model.EndCompanion(d).head(n_dir_[dd]);
    }
  }
  // r = r_0 + sum_d (B_d q_d) e_d [+ (U_d q_d) e_t], r' = r_0' + sum_d (B'_d q_d) e_d + (B_d q_d)
  // e_d' [+ ((kappa . e_d) B_d q_d) e_t + (U_d q_d) e_t'] per column
  const int nq = n_quad_;
  position_map_ = Eigen::MatrixXd::Zero(3 * nq, n_ - 2);
  slope_map_ = Eigen::MatrixXd::Zero(3 * nq, n_ - 2);
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    for (int k = 0; k < n_dir_[dd]; ++k) {
      const int j = offset_[dd] + k;
      for (int c = 0; c < 3; ++c) {
        const auto cc = static_cast<std::size_t>(c);
        auto position = position_map_.block(c * nq, j, nq, 1).array();
        auto slope = slope_map_.block(c * nq, j, nq, 1).array();
        position = b_[dd].col(k).array() * e_[dd][cc].array();
        slope = db_[dd].col(k).array() * e_[dd][cc].array() +
                b_[dd].col(k).array() * de_[dd][cc].array();
        if (d > 0 && companions_) {
          position += cu_[dd].col(k).array() * e_[0][cc].array();
          slope += kappa_d_[dd].array() * b_[dd].col(k).array() * e_[0][cc].array() +
                   cu_[dd].col(k).array() * de_[0][cc].array();
        }
      }
    }
  }
  if (single_) {
    const Eigen::Index rows = position_map_.rows();
    motion_map_f_.resize(2 * rows, n_ - 2);
    motion_map_f_.topRows(rows) = position_map_.cast<float>();
    motion_map_f_.bottomRows(rows) = slope_map_.cast<float>();
  }
}

void ModalRemainder::Kinematics(const double* q, const double* q_dot,
                                ModalRemainderWorkspace& ws) const noexcept {
  const int nq = n_quad_;
  const Eigen::Map<const Eigen::VectorXd> qt(q, n_ - 2);
  const Eigen::Map<const Eigen::VectorXd> vt(q_dot, n_ - 2);
  if (single_) {
    // positions and slopes in one pass over the map, the velocities over its top half
    ws.q_f = qt.cast<float>();
    ws.q_dot_f = vt.cast<float>();
    ws.motion_f.noalias() = motion_map_f_ * ws.q_f;
    const Eigen::Index points = nq;
    ws.velocity_f.noalias() = motion_map_f_.topRows(3 * points) * ws.q_dot_f;
    for (Eigen::Index c = 0; c < 3; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      ws.r[cc] = r0_[cc] + ws.motion_f.segment(c * points, points).cast<double>();
      ws.dr_ds[cc] = dr0_[cc] + ws.motion_f.segment((3 + c) * points, points).cast<double>();
      ws.r_dot[cc] = ws.velocity_f.segment(c * points, points).cast<double>();
    }
    Coupling(q, q_dot, ws);
    return;
  }
  ws.displacement.noalias() = position_map_ * qt;
  ws.slope.noalias() = slope_map_ * qt;
  ws.velocity.noalias() = position_map_ * vt;
  for (int c = 0; c < 3; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    ws.r[cc] = r0_[cc] + ws.displacement.segment(c * nq, nq);
    ws.dr_ds[cc] = dr0_[cc] + ws.slope.segment(c * nq, nq);
    ws.r_dot[cc] = ws.velocity.segment(c * nq, nq);
  }
  Coupling(q, q_dot, ws);
}

void ModalRemainder::Positions(const double* q, ModalRemainderWorkspace& ws) const noexcept {
  const int nq = n_quad_;
  ws.displacement.noalias() = position_map_ * Eigen::Map<const Eigen::VectorXd>(q, n_ - 2);
  for (int c = 0; c < 3; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    ws.r[cc] = r0_[cc] + ws.displacement.segment(c * nq, nq);
  }
  ws.x0 = p_drogue_A_;
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const Eigen::Map<const Eigen::VectorXd> qd(q + offset_[dd], n_dir_[dd]);
    ws.x0 += b_end_[dd].dot(qd) * e_end_[dd];
    if (d > 0 && companions_) ws.x0 += cu_end_[dd].dot(qd) * e_end_[0];
  }
}

void ModalRemainder::Coupling(const double* q, const double* q_dot,
                              ModalRemainderWorkspace& ws) const noexcept {
  ws.x0 = p_drogue_A_;
  ws.x0_dot.setZero();
  for (int d = 0; d < 3; ++d) {
    const auto dd = static_cast<std::size_t>(d);
    const int nd = n_dir_[dd];
    const Eigen::Map<const Eigen::VectorXd> qd(q + offset_[dd], nd);
    const Eigen::Map<const Eigen::VectorXd> vd(q_dot + offset_[dd], nd);
    ws.x0 += b_end_[dd].dot(qd) * e_end_[dd];
    ws.x0_dot += b_end_[dd].dot(vd) * e_end_[dd];
    if (d > 0 && companions_) {
      ws.x0 += cu_end_[dd].dot(qd) * e_end_[0];
      ws.x0_dot += cu_end_[dd].dot(vd) * e_end_[0];
    }
  }
  const int nr = n_ - 2;
  ws.axis_D = RotateByVector(q[nr] * e_rot_[0] + q[nr + 1] * e_rot_[1], axis0_);
  ws.omega_D = q_dot[nr] * e_rot_[0] + q_dot[nr + 1] * e_rot_[1];
}

void ModalRemainder::Forces(ModalRemainderWorkspace& ws, const ModalLoadsInput& in, bool frame,
                            double* out) const noexcept {
  const SteadyStateParams& sp = steady_params_;
  const HoseAir air{in.density, sp.air.viscosity};
  const double mu = sp.linear_density;
  for (PointVector& l : ws.load) l.resize(n_quad_);
  // the hose's aerodynamic load per unstretched length at each point
  for (int i = 0; i < n_quad_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 r(ws.r[0](i), ws.r[1](i), ws.r[2](i));
    const Vec3 dr(ws.dr_ds[0](i), ws.dr_ds[1](i), ws.dr_ds[2](i));
    const Vec3 r_dot(ws.r_dot[0](i), ws.r_dot[1](i), ws.r_dot[2](i));
    // air relative to the element: the element moves with the turning frame and relative to it
    const Vec3 v_rel = in.air_A[k] - in.w_A.cross(r) - r_dot;
    const double stretch = dr.norm();
    const Vec3 f = stretch * HoseAeroLoad(sp.hose_aero, air, v_rel, dr * (1.0 / stretch), s_(i));
    for (int c = 0; c < 3; ++c) ws.load[static_cast<std::size_t>(c)](i) = f[c];
  }
  if (frame) {
    // and the inertia of the moving frame, -mu a with FrameAcceleration's
    // a = a_0 + dw x r + w x (w x r) + 2 w x r_dot, as matrices on all points at once
    const Mat3 w_x = Skew(in.w_A);
    const Mat3 turn = Skew(in.dw_A) + w_x * w_x;
    const Mat3 coriolis = 2.0 * w_x;
    for (int c = 0; c < 3; ++c) {
      ws.load[static_cast<std::size_t>(c)].array() -=
          mu * (in.a_origin_A[c] + turn(c, 0) * ws.r[0].array() + turn(c, 1) * ws.r[1].array() +
                turn(c, 2) * ws.r[2].array() + coriolis(c, 0) * ws.r_dot[0].array() +
                coriolis(c, 1) * ws.r_dot[1].array() + coriolis(c, 2) * ws.r_dot[2].array());
    }
  }
  // the basket: aerodynamic, and with the frame its inertia and the contact load
  const DrogueAeroLoads basket =
      BasketCanopyAero(sp.drogue, canopy_offset_, in.density, in.air_basket_A, in.w_A,
                       {ws.x0, ws.x0_dot, ws.axis_D, ws.omega_D});
  Vec3 basket_force = basket.force;
  Vec3 basket_moment = basket.moment_x0;
  if (frame) {
    const double m = sp.drogue.mass;
    const Vec3 d_cg = -sp.drogue.cg_offset * ws.axis_D;
    const Vec3 a_cg = FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, ws.x0 + d_cg, ws.x0_dot);
    basket_force += -m * a_cg + in.contact_force_A;
    basket_moment += d_cg.cross(-m * a_cg) + in.contact_point_A.cross(in.contact_force_A);
  }
  // projections onto the test functions, the tangential direction last: its share also goes to
  // the transverse functions' companions (which move along e_t)
  for (int d = 2; d >= 0; --d) {
    const auto dd = static_cast<std::size_t>(d);
    const auto& e = e_[dd];
    ws.projected.array() =
        w_ds_.array() * (e[0].array() * ws.load[0].array() + e[1].array() * ws.load[1].array() +
                         e[2].array() * ws.load[2].array());
    Eigen::Map<Eigen::VectorXd> o(out + offset_[dd], n_dir_[dd]);
    o.noalias() = b_[dd].transpose() * ws.projected;
    const double end = e_end_[dd].dot(basket_force);
    o += end * b_end_[dd];
    if (d == 0 && companions_) {
      for (int t = 1; t < 3; ++t) {
        const auto tt = static_cast<std::size_t>(t);
        Eigen::Map<Eigen::VectorXd> ot(out + offset_[tt], n_dir_[tt]);
        ot.noalias() += cu_[tt].transpose() * ws.projected;
        ot += end * cu_end_[tt];
      }
    }
  }
  out[n_ - 2] = e_rot_[0].dot(basket_moment);
  out[n_ - 1] = e_rot_[1].dot(basket_moment);
  Eigen::Map<Eigen::VectorXd>(out, n_) -= q_aero0_;
}

void ModalRemainder::AddLinearPart(const double* q, const double* q_dot,
                                   double* out) const noexcept {
  Eigen::Map<Eigen::VectorXd> o(out, n_);
  o.noalias() += k_aero_ * Eigen::Map<const Eigen::VectorXd>(q, n_);
  o.noalias() += damping_ * Eigen::Map<const Eigen::VectorXd>(q_dot, n_);
}

}  // namespace aar
