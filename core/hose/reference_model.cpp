#include "core/hose/reference_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "core/drogue/basket_body.hpp"

namespace aar {
namespace {

/// Cross-product matrix [v]_x with [v]_x w = v x w.
Mat3 Skew(const Vec3& v) noexcept {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

}  // namespace

ReferenceModel::ReferenceModel(const ReferenceModelParams& params)
    : params_(params),
      n_(params.segments),
      l0_(params.steady.length / params.segments),
      root_length_(l0_) {
  if (n_ < 2 || n_ > kMaxReferenceSegments) {
    throw std::invalid_argument("reference model: segments must be in [2, " +
                                std::to_string(kMaxReferenceSegments) + "]");
  }
}

Vec3 ReferenceModel::Node(const double* y, int i) const noexcept {
  if (i <= 0) return Vec3::Zero();
  const double* p = y + StateIndex(i, 0);
  return Vec3(p[0], p[1], p[2]);
}

Vec3 ReferenceModel::NodeVelocity(const double* y, int i) const noexcept {
  if (i <= 0) return Vec3::Zero();
  const double* p = y + StateIndex(i, 3);
  return Vec3(p[0], p[1], p[2]);
}

Vec3 ReferenceModel::Axis(const double* y) const noexcept {
  const double* p = y + StateIndex(n_ + 1, 0);
  return Vec3(p[0], p[1], p[2]).normalized();
}

Vec3 ReferenceModel::AngularVelocity(const double* y) const noexcept {
  const double* p = y + StateIndex(n_ + 1, 3);
  const Vec3 a = Axis(y);
  const Vec3 w(p[0], p[1], p[2]);
  return w - w.dot(a) * a;
}

void ReferenceModel::AirPoints(const double* y, Vec3* points_A) const noexcept {
  for (int j = 1; j <= n_; ++j) points_A[j - 1] = 0.5 * (Node(y, j - 1) + Node(y, j));
  points_A[n_] = Node(y, n_);
}

double ReferenceModel::NodeMass(int i) const noexcept {
  const double mu = params_.steady.linear_density;
  if (i <= 0) return mu * (0.5 * root_length_);
  if (i == 1) return mu * (0.5 * (root_length_ + l0_));
  return i < n_ ? mu * l0_ : 0.5 * (mu * l0_);
}

bool ReferenceModel::TakeInRootNode(std::vector<double>& y) {
  if (n_ <= 2) return false;
  y.erase(y.begin(), y.begin() + 6);
  root_length_ += l0_;
  --n_;
  return true;
}

bool ReferenceModel::PayOutRootNode(std::vector<double>& y) {
  if (n_ >= kMaxReferenceSegments || !(root_length_ > l0_)) return false;
  // the new node at unstretched l_r - l_0 from the root on the straight segment to node 1
  const double f = (root_length_ - l0_) / root_length_;
  const Vec3 x = f * Node(y.data(), 1);
  const Vec3 v = f * NodeVelocity(y.data(), 1);
  const std::array<double, 6> node{x.x(), x.y(), x.z(), v.x(), v.y(), v.z()};
  y.insert(y.begin(), node.begin(), node.end());
  root_length_ -= l0_;
  ++n_;
  return true;
}

double ReferenceModel::SegmentTension(const double* y, int j) const noexcept {
  const Vec3 d = Node(y, j) - Node(y, j - 1);
  const double len = d.norm();
  const double rate = d.dot(NodeVelocity(y, j) - NodeVelocity(y, j - 1)) / len;
  const double l = SegmentLength(j);
  // the root segment's strain rate loses the unstretched hose the reel moves through the exit
  const double reel = j == 1 ? root_rate_ * len / (l * l) : 0.0;
  return params_.steady.axial_stiffness *
         (len / l - 1.0 + params_.internal_damping * rate / l - params_.internal_damping * reel);
}

double ReferenceModel::RootTension(const double* y) const noexcept {
  // tensions at the midpoints s = l_r/2 and l_r + l0/2, extrapolated linearly to s = 0 (the
  // weight l_r/(l_r + l0) is 1/2 to the bit at l_r = l0)
  const double w = root_length_ / (root_length_ + l0_);
  return (1.0 + w) * SegmentTension(y, 1) - w * SegmentTension(y, 2);
}

double ReferenceModel::RootTensionPerReelRate(const double* y) const noexcept {
  const double w = root_length_ / (root_length_ + l0_);
  const double len = Node(y, 1).norm();
  return (1.0 + w) * params_.steady.axial_stiffness * params_.internal_damping * len /
         (root_length_ * root_length_);
}

double ReferenceModel::LeastTension(const double* y) const noexcept {
  double least = SegmentTension(y, 1);
  for (int j = 2; j <= n_; ++j) least = std::min(least, SegmentTension(y, j));
  return least;
}

Vec3 ReferenceModel::PointAt(const double* y, double s) const noexcept {
  if (s < root_length_) {
    const double f = std::max(s, 0.0) / root_length_;
    return f * Node(y, 1);
  }
  // node j at s = l_r + (j - 1) l0 (s / l0 to the bit at l_r = l0)
  const double x = std::clamp((s - (root_length_ - l0_)) / l0_, 1.0, static_cast<double>(n_));
  const int j = std::min(static_cast<int>(x), n_ - 1);
  const double f = x - j;
  return (1.0 - f) * Node(y, j) + f * Node(y, j + 1);
}

void ReferenceModel::Derivative(const double* y, const ReferenceLoadsInput& in,
                                double* y_dot) const noexcept {
  const SteadyStateParams& sp = params_.steady;
  const double ea = sp.axial_stiffness;
  const double mu = sp.linear_density;
  const double m = sp.drogue.mass;
  const Vec3 g_A(0.0, 0.0, sp.gravity);
  const HoseAir air{in.density, sp.air.viscosity};
  std::array<Vec3, kMaxReferenceSegments + 1> force{};  // on nodes 0..N
  std::array<Vec3, kMaxReferenceSegments + 1> t{};      // t[j], segment j = 1..N
  std::array<double, kMaxReferenceSegments + 1> len{};
  for (int i = 0; i <= n_; ++i) force[static_cast<std::size_t>(i)].setZero();

  for (int j = 1; j <= n_; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    const Vec3 xa = Node(y, j - 1);
    const Vec3 xb = Node(y, j);
    const Vec3 va = NodeVelocity(y, j - 1);
    const Vec3 vb = NodeVelocity(y, j);
    const Vec3 d = xb - xa;
    len[jj] = d.norm();
    t[jj] = d / len[jj];
    const double rate = t[jj].dot(vb - va);
    const double l = SegmentLength(j);
    // the root segment's strain rate loses the unstretched hose the reel moves through the exit
    const double reel = j == 1 ? root_rate_ * len[jj] / (l * l) : 0.0;
    const double tension = ea * (len[jj] / l - 1.0 + params_.internal_damping * rate / l -
                                 params_.internal_damping * reel);
    // each half of the segment at its own node's velocity (trapezoidal rule): a midpoint
    // velocity would leave the node-to-node zig-zag without aerodynamic damping
    const Vec3& u = in.air_A[jj - 1];
    // its midpoint's arc length from the root (to the bit the fixed length's at l_r = l0)
    const double s_mid = j == 1 ? 0.5 * root_length_ : (j - 0.5) * l0_ + (root_length_ - l0_);
    const Vec3 fa = HoseAeroLoad(sp.hose_aero, air, u - in.w_A.cross(xa) - va, t[jj], s_mid);
    const Vec3 fb = HoseAeroLoad(sp.hose_aero, air, u - in.w_A.cross(xb) - vb, t[jj], s_mid);
    force[jj] += -tension * t[jj] + 0.5 * len[jj] * fb;
    force[jj - 1] += tension * t[jj] + 0.5 * len[jj] * fa;
  }
  // bending springs E = kb (1 - t_a . t_b) between consecutive segments (and the root tangent)
  const double kb = params_.bending_stiffness / l0_;
  if (kb > 0.0) {
    // at node 1 the spring of the two segments' mean length (l0 to the bit at l_r = l0)
    const double kb1 = params_.bending_stiffness / (0.5 * (root_length_ + l0_));
    for (int i = 1; i < n_; ++i) {
      const auto a = static_cast<std::size_t>(i);
      const auto b = a + 1;
      const double k_i = i == 1 ? kb1 : kb;
      const double c = t[a].dot(t[b]);
      const Vec3 grad_a = -k_i * (t[b] - c * t[a]) / len[a];  // dE/d d_a
      const Vec3 grad_b = -k_i * (t[a] - c * t[b]) / len[b];  // dE/d d_b
      force[a] -= grad_a;
      force[a - 1] += grad_a;
      force[b] -= grad_b;
      force[b - 1] += grad_b;
    }
    if (params_.root == RootCondition::kClamped) {
      const Vec3& tr = params_.root_tangent_A;
      const double kb_root = params_.bending_stiffness / root_length_;
      const Vec3 grad = -kb_root * (tr - tr.dot(t[1]) * t[1]) / len[1];
      force[1] -= grad;
    }
  }
  // paying out, node 1 accelerates the hose that joins it from rest at the exit
  if (root_rate_ > 0.0) force[1] -= (0.5 * mu * root_rate_) * NodeVelocity(y, 1);
  // nodes 1..N-1: free masses
  const double m_node = mu * l0_;
  for (int i = 1; i < n_; ++i) {
    const Vec3 x = Node(y, i);
    const Vec3 v = NodeVelocity(y, i);
    const Vec3 a_frame = FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, x, v);
    const double m_i = i == 1 ? NodeMass(1) : m_node;
    const Vec3 acc = force[static_cast<std::size_t>(i)] / m_i + g_A - a_frame;
    double* out = y_dot + StateIndex(i, 0);
    for (int k = 0; k < 3; ++k) {
      out[k] = v(k);
      out[3 + k] = acc(k);
    }
  }
  // node N with the basket pinned to it
  const double m_end = 0.5 * m_node;
  const Vec3 x0 = Node(y, n_);
  const Vec3 v0 = NodeVelocity(y, n_);
  const Vec3 axis = Axis(y);
  const Vec3 omega = AngularVelocity(y);
  const Vec3 d = -sp.drogue.cg_offset * axis;
  const Vec3 v_cg = v0 + omega.cross(d);
  const DrogueAeroLoads aero = BasketCanopyAero(sp.drogue, params_.canopy_offset, in.density,
                                                in.air_basket_A, in.w_A, {x0, v0, axis, omega});
  const Vec3 basket_gravity_inertia =
      m * (g_A - FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, x0 + d, v_cg));
  const Vec3 end_frame_load =
      m_end * (g_A - FrameAcceleration(in.a_origin_A, in.w_A, in.dw_A, x0, v0));
  const Vec3 f_total = force[static_cast<std::size_t>(n_)] + end_frame_load + aero.force +
                       basket_gravity_inertia - m * omega.cross(omega.cross(d)) +
                       in.contact_force_A;
  const Mat3 inertia_x0 = BasketInertiaA(params_.inertia_cg_D, axis) +
                          m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  const Vec3 moment = aero.moment_x0 + d.cross(basket_gravity_inertia) -
                      omega.cross(inertia_x0 * omega) + in.contact_moment_A;
  Eigen::Matrix<double, 3, 2> p;
  p.col(0) = NormalInVerticalPlane(axis);
  p.col(1) = axis.cross(p.col(0));
  Eigen::Matrix<double, 5, 5> lhs;
  lhs.topLeftCorner<3, 3>() = (m_end + m) * Mat3::Identity();
  lhs.topRightCorner<3, 2>() = -m * Skew(d) * p;
  lhs.bottomLeftCorner<2, 3>() = lhs.topRightCorner<3, 2>().transpose();
  lhs.bottomRightCorner<2, 2>() = p.transpose() * inertia_x0 * p;
  Eigen::Matrix<double, 5, 1> rhs;
  rhs.head<3>() = f_total;
  rhs.tail<2>() = p.transpose() * moment;
  const Eigen::Matrix<double, 5, 1> sol = lhs.ldlt().solve(rhs);
  const Vec3 beta_dot = p * sol.tail<2>();
  double* out = y_dot + StateIndex(n_, 0);
  for (int k = 0; k < 3; ++k) {
    out[k] = v0(k);
    out[3 + k] = sol(k);
  }
  const Vec3 axis_dot = omega.cross(axis);
  double* basket = y_dot + StateIndex(n_ + 1, 0);
  for (int k = 0; k < 3; ++k) {
    basket[k] = axis_dot(k);
    basket[3 + k] = beta_dot(k);
  }
}

std::vector<double> ReferenceModel::StateOnSteadyShape(const SteadyStateResult& steady) const {
  std::vector<double> y(static_cast<std::size_t>(size()), 0.0);
  const auto& samples = steady.samples;
  const int last = static_cast<int>(samples.size()) - 1;
  for (int i = 1; i <= n_; ++i) {
    const double x = static_cast<double>(i) * last / n_;
    const int j = std::min(static_cast<int>(x), last - 1);
    const double f = x - j;
    const Vec3 p = (1.0 - f) * samples[static_cast<std::size_t>(j)].p_A +
                   f * samples[static_cast<std::size_t>(j) + 1].p_A;
    for (int k = 0; k < 3; ++k) y[StateIndex(i, k)] = p(k);
  }
  const Vec3 axis = steady.drogue.axis_forward.normalized();
  for (int k = 0; k < 3; ++k) y[StateIndex(n_ + 1, k)] = axis(k);
  return y;
}

double ReferenceModel::SolveStatic(const ReferenceAirSampler& air, ReferenceLoadsInput in,
                                   std::vector<double>& y, int max_iterations) const {
  const int nu = 3 * n_ + 2;
  const Vec3 axis0 = Axis(y.data());
  const Vec3 e1 = NormalInVerticalPlane(axis0);
  const Vec3 e2 = axis0.cross(e1);
  // unknowns: node positions, two rotations of the axis from axis0
  Eigen::VectorXd z(nu);
  for (int i = 1; i <= n_; ++i) z.segment<3>(3 * Eigen::Index{i - 1}) = Node(y.data(), i);
  z(nu - 2) = 0.0;
  z(nu - 1) = 0.0;
  std::vector<double> work(y.size(), 0.0);
  std::vector<double> y_dot(y.size(), 0.0);
  std::vector<Vec3> points(static_cast<std::size_t>(n_ + 1));
  std::vector<Vec3> samples(static_cast<std::size_t>(n_ + 1));
  auto fill = [&](const Eigen::VectorXd& zz) {
    std::fill(work.begin(), work.end(), 0.0);
    for (int i = 1; i <= n_; ++i) {
      for (int k = 0; k < 3; ++k) {
        work[StateIndex(i, k)] = zz(3 * (i - 1) + k);
      }
    }
    const Vec3 axis = RotateByVector(zz(nu - 2) * e1 + zz(nu - 1) * e2, axis0);
    for (int k = 0; k < 3; ++k) work[StateIndex(n_ + 1, k)] = axis(k);
  };
  auto residual = [&](const Eigen::VectorXd& zz, Eigen::VectorXd& r) {
    fill(zz);
    Derivative(work.data(), in, y_dot.data());
    for (int i = 1; i <= n_; ++i) {
      for (int k = 0; k < 3; ++k) {
        r(3 * (i - 1) + k) = y_dot[StateIndex(i, 3 + k)];
      }
    }
    const Vec3 alpha(y_dot[StateIndex(n_ + 1, 3)], y_dot[StateIndex(n_ + 1, 4)],
                     y_dot[StateIndex(n_ + 1, 5)]);
    r(nu - 2) = alpha.dot(e1);
    r(nu - 1) = alpha.dot(e2);
  };
  auto sample_air = [&](const Eigen::VectorXd& zz) {
    fill(zz);
    AirPoints(work.data(), points.data());
    if (!air(points.data(), n_ + 1, samples.data())) return false;
    for (int j = 0; j < n_; ++j) {
      in.air_A[static_cast<std::size_t>(j)] = samples[static_cast<std::size_t>(j)];
    }
    in.air_basket_A = samples[static_cast<std::size_t>(n_)];
    return true;
  };
  Eigen::VectorXd r(nu), rp(nu), rm(nu);
  Eigen::MatrixXd jac(nu, nu);
  constexpr double kStep = 1e-6;  // central-difference step [m, rad]
  double worst = 0.0;
  for (int it = 0; it < max_iterations; ++it) {
    if (!sample_air(z)) return std::numeric_limits<double>::infinity();
    residual(z, r);
    worst = r.cwiseAbs().maxCoeff();
    if (worst < 1e-10) break;
    for (int c = 0; c < nu; ++c) {
      const double keep = z(c);
      z(c) = keep + kStep;
      residual(z, rp);
      z(c) = keep - kStep;
      residual(z, rm);
      z(c) = keep;
      jac.col(c) = (rp - rm) / (2.0 * kStep);
    }
    const Eigen::VectorXd dz = jac.partialPivLu().solve(r);
    z -= dz;
    if (dz.cwiseAbs().maxCoeff() < 1e-12) {
      sample_air(z);
      residual(z, r);
      worst = r.cwiseAbs().maxCoeff();
      break;
    }
  }
  fill(z);
  y = work;
  return worst;
}

}  // namespace aar
