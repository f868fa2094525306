#include "core/hose/linear_plant.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

namespace aar {
namespace {

/// Central-difference step of the exit velocity [m/s] and acceleration [m/s^2]: the loads are
/// smooth in them (quadratic drag about the steady relative wind of ~100 m/s, linear frame loads).
constexpr double kInputStep = 1e-4;
/// Central-difference step of the reference state [m, m/s, -, rad/s]: the strain of a segment
/// changes by h / l_0 ~ 3e-6, far above the rounding of the strain (1e-16) and far below the
/// strain's nonlinearity.
constexpr double kReferenceStep = 1e-6;
/// |lambda| below which an eigenvalue is a neutral direction, not a mode [rad/s].
constexpr double kNeutral = 1e-6;
/// Coupling between the lateral and in-plane states, relative to the largest entry of A, below
/// which the two sets count as decoupled: the central differences of a mirror-symmetric
/// configuration cancel to a few roundings of the entries (1e-16 relative), a real coupling (a
/// wake's asymmetry) is of the order of the flow's share of the loads (1e-4 and more) [-].
constexpr double kDecoupled = 1e-12;

/// The oscillatory modes of eigenvalues `lambda` (one of each pair, above kNeutral).
void AddModes(const Eigen::VectorXcd& lambda, bool lateral, std::vector<PlantMode>& modes) {
  for (Eigen::Index i = 0; i < lambda.size(); ++i) {
    if (!(lambda(i).imag() > 0.0)) continue;  // one of each conjugate pair; no real modes
    const double omega_n = std::abs(lambda(i));
    if (omega_n < kNeutral) continue;
    modes.push_back({omega_n / (2.0 * M_PI), -lambda(i).real() / omega_n, lateral});
  }
}

/// Share of nonzero entries of A below which the frequency response uses a sparse LU [-].
constexpr double kSparseShare = 0.1;

/// The unit vectors of the two inputs (sway, heave) in A.
Vec3 InputDirection(int k) { return k == 0 ? Vec3::UnitY() : Vec3::UnitZ(); }

}  // namespace

LinearPlant ModalPlant(const ModalModel& model, RelativeWind wind) {
  const bool on_hose = wind == RelativeWind::kHoseAndBasket || wind == RelativeWind::kHose;
  const bool on_basket = wind == RelativeWind::kHoseAndBasket || wind == RelativeWind::kBasket;
  const int n = model.size();
  const int nx = 2 * n;
  const ModalModelParams& params = model.params();
  LinearPlant p;
  p.A = model.FirstOrderMatrix();
  p.Bv = Eigen::MatrixXd::Zero(nx, kPlantInputs);
  p.Ba = Eigen::MatrixXd::Zero(nx, kPlantInputs);
  p.C = Eigen::MatrixXd::Zero(kPlantOutputs, nx);
  p.Dv = Eigen::MatrixXd::Zero(kPlantOutputs, kPlantInputs);
  p.Da = Eigen::MatrixXd::Zero(kPlantOutputs, kPlantInputs);
  ModalShape shape;
  CoordinateVector acc(n);
  const Vec3 x0_steady = model.steady().p_drogue_A;
  // accelerations (n) and outputs (4) at the state x = (q, q dot) and the exit's motion
  auto evaluate = [&](const Eigen::VectorXd& x, const Vec3& exit_velocity, const Vec3& exit_accel,
                      Eigen::VectorXd& q_ddot, Eigen::Vector4d& y) {
    ModalLoadsInput in = model.steady_air();
    if (on_hose) {
      for (int i = 0; i < model.points(); ++i) {
        in.air_A[static_cast<std::size_t>(i)] -= exit_velocity;
      }
    }
    if (on_basket) in.air_basket_A -= exit_velocity;
    in.a_origin_A = exit_accel;
    const double tension =
        model.AccelerationsAndRootTension(x.data(), x.data() + n, in, shape, acc.data());
    q_ddot = acc.head(n);
    y.head<3>() = shape.x0 - x0_steady;
    y(kPlantTension) = tension;
  };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nx);
  Eigen::VectorXd acc_plus(n), acc_minus(n);
  Eigen::Vector4d y_plus, y_minus;
  for (int j = 0; j < nx; ++j) {
    const double h = j < n ? params.fd_step_position : params.fd_step_velocity;
    x(j) = h;
    evaluate(x, Vec3::Zero(), Vec3::Zero(), acc_plus, y_plus);
    x(j) = -h;
    evaluate(x, Vec3::Zero(), Vec3::Zero(), acc_minus, y_minus);
    x(j) = 0.0;
    p.C.col(j) = (y_plus - y_minus) / (2.0 * h);
  }
  for (int k = 0; k < kPlantInputs; ++k) {
    const Vec3 e = kInputStep * InputDirection(k);
    evaluate(x, e, Vec3::Zero(), acc_plus, y_plus);
    evaluate(x, -e, Vec3::Zero(), acc_minus, y_minus);
    p.Bv.col(k).tail(n) = (acc_plus - acc_minus) / (2.0 * kInputStep);
    p.Dv.col(k) = (y_plus - y_minus) / (2.0 * kInputStep);
    evaluate(x, Vec3::Zero(), e, acc_plus, y_plus);
    evaluate(x, Vec3::Zero(), -e, acc_minus, y_minus);
    p.Ba.col(k).tail(n) = (acc_plus - acc_minus) / (2.0 * kInputStep);
    p.Da.col(k) = (y_plus - y_minus) / (2.0 * kInputStep);
  }
  // mode sorting: the coordinates' own masses; binormal functions and the first basket rotation
  // (about the normal in the vertical plane of its axis: a yaw) leave the steady plane
  p.weight = Eigen::VectorXd::Zero(nx);
  p.lateral = Eigen::VectorXd::Zero(nx);
  const int n_t = model.functions()[0];
  const int n_n = model.functions()[1];
  for (int j = 0; j < n; ++j) {
    p.weight(j) = model.mass()(j, j);
    if ((j >= n_t + n_n && j < n - 2) || j == n - 2) {
      p.lateral(j) = 1.0;
      p.lateral(n + j) = 1.0;
    }
  }
  return p;
}

LinearPlant ReferencePlant(const ReferenceModel& model, const std::vector<double>& y_eq,
                           const ReferenceLoadsInput& steady, RelativeWind wind) {
  const bool on_hose = wind == RelativeWind::kHoseAndBasket || wind == RelativeWind::kHose;
  const bool on_basket = wind == RelativeWind::kHoseAndBasket || wind == RelativeWind::kBasket;
  const int n = model.size();
  const int segments = model.segments();
  LinearPlant p;
  p.A = Eigen::MatrixXd::Zero(n, n);
  p.Bv = Eigen::MatrixXd::Zero(n, kPlantInputs);
  p.Ba = Eigen::MatrixXd::Zero(n, kPlantInputs);
  p.C = Eigen::MatrixXd::Zero(kPlantOutputs, n);
  p.Dv = Eigen::MatrixXd::Zero(kPlantOutputs, kPlantInputs);
  p.Da = Eigen::MatrixXd::Zero(kPlantOutputs, kPlantInputs);
  const Vec3 x0_steady = model.Node(y_eq.data(), segments);
  std::vector<double> y = y_eq, f_plus(y_eq.size()), f_minus(y_eq.size());
  auto derivative = [&](const Vec3& exit_velocity, const Vec3& exit_accel,
                        std::vector<double>& out) {
    ReferenceLoadsInput in = steady;
    if (on_hose) {
      for (int j = 0; j < segments; ++j) in.air_A[static_cast<std::size_t>(j)] -= exit_velocity;
    }
    if (on_basket) in.air_basket_A -= exit_velocity;
    in.a_origin_A = exit_accel;
    model.Derivative(y.data(), in, out.data());
  };
  auto outputs = [&] {
    Eigen::Vector4d out;
    out.head<3>() = model.Node(y.data(), segments) - x0_steady;
    out(kPlantTension) = model.RootTension(y.data());
    return out;
  };
  const Eigen::Map<const Eigen::VectorXd> fp(f_plus.data(), n);
  const Eigen::Map<const Eigen::VectorXd> fm(f_minus.data(), n);
  for (int j = 0; j < n; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    y[jj] = y_eq[jj] + kReferenceStep;
    derivative(Vec3::Zero(), Vec3::Zero(), f_plus);
    const Eigen::Vector4d out_plus = outputs();
    y[jj] = y_eq[jj] - kReferenceStep;
    derivative(Vec3::Zero(), Vec3::Zero(), f_minus);
    const Eigen::Vector4d out_minus = outputs();
    y[jj] = y_eq[jj];
    p.A.col(j) = (fp - fm) / (2.0 * kReferenceStep);
    p.C.col(j) = (out_plus - out_minus) / (2.0 * kReferenceStep);
  }
  for (int k = 0; k < kPlantInputs; ++k) {
    const Vec3 e = kInputStep * InputDirection(k);
    derivative(e, Vec3::Zero(), f_plus);
    derivative(-e, Vec3::Zero(), f_minus);
    p.Bv.col(k) = (fp - fm) / (2.0 * kInputStep);
    derivative(Vec3::Zero(), e, f_plus);
    derivative(Vec3::Zero(), -e, f_minus);
    p.Ba.col(k) = (fp - fm) / (2.0 * kInputStep);
  }
  // mode sorting: node masses on the node positions (the basket's at the end node), the basket's
  // transverse inertia on its axis; lateral: the y components
  p.weight = Eigen::VectorXd::Zero(n);
  p.lateral = Eigen::VectorXd::Zero(n);
  const ReferenceModelParams& params = model.params();
  const double m_node = params.steady.linear_density * model.segment_length();
  for (int i = 1; i <= segments; ++i) {
    const double m = i < segments ? m_node : 0.5 * m_node + params.steady.drogue.mass;
    for (int c = 0; c < 3; ++c) p.weight(6 * (i - 1) + c) = m;
    p.lateral(6 * (i - 1) + 1) = 1.0;  // y
    p.lateral(6 * (i - 1) + 4) = 1.0;  // its rate
  }
  const double inertia = params.inertia_cg_D.tail<2>().mean();
  for (int c = 0; c < 3; ++c) p.weight(6 * segments + c) = inertia;
  // the axis's y component, and the angular velocity about x and z (a yaw of an axis in x-z)
  p.lateral(6 * segments + 1) = 1.0;
  p.lateral(6 * segments + 3) = 1.0;
  p.lateral(6 * segments + 5) = 1.0;
  return p;
}

std::vector<PlantMode> Modes(const LinearPlant& plant) {
  std::vector<PlantMode> modes;
  std::vector<Eigen::Index> in_plane, lateral;
  for (Eigen::Index i = 0; i < plant.A.rows(); ++i) {
    (plant.lateral(i) > 0.5 ? lateral : in_plane).push_back(i);
  }
  const double scale = plant.A.cwiseAbs().maxCoeff();
  const double coupling = lateral.empty() || in_plane.empty()
                              ? 0.0
                              : std::max(plant.A(lateral, in_plane).cwiseAbs().maxCoeff(),
                                         plant.A(in_plane, lateral).cwiseAbs().maxCoeff());
  if (coupling <= kDecoupled * scale) {
    for (const bool is_lateral : {false, true}) {
      const std::vector<Eigen::Index>& set = is_lateral ? lateral : in_plane;
      if (set.empty()) continue;
      const Eigen::MatrixXd block = plant.A(set, set);
      const Eigen::EigenSolver<Eigen::MatrixXd> solver(block, false);
      AddModes(solver.eigenvalues(), is_lateral, modes);
    }
  } else {
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(plant.A);
    for (Eigen::Index i = 0; i < plant.A.rows(); ++i) {
      const Eigen::VectorXcd v = solver.eigenvectors().col(i);
      const double total = plant.weight.dot(v.cwiseAbs2());
      const double out = plant.weight.cwiseProduct(plant.lateral).dot(v.cwiseAbs2());
      AddModes(solver.eigenvalues().segment(i, 1), out > 0.5 * total, modes);
    }
  }
  std::sort(modes.begin(), modes.end(),
            [](const PlantMode& a, const PlantMode& b) { return a.frequency_hz < b.frequency_hz; });
  return modes;
}

Eigen::Matrix<std::complex<double>, kPlantOutputs, kPlantInputs> FrequencyResponse(
    const LinearPlant& plant, double omega) {
  using Complex = std::complex<double>;
  const Eigen::Index n = plant.A.rows();
  const Complex s(0.0, omega);
  const Eigen::MatrixXcd rhs = s * plant.Bv.cast<Complex>() + (s * s) * plant.Ba.cast<Complex>();
  Eigen::MatrixXcd x;
  const Eigen::Index nonzero = (plant.A.array() != 0.0).count();
  if (static_cast<double>(nonzero) < kSparseShare * static_cast<double>(n * n)) {
    // a banded lumped model: sparse LU instead of the dense O(n^3) one
    Eigen::SparseMatrix<Complex> m(n, n);
    std::vector<Eigen::Triplet<Complex>> entries;
    entries.reserve(static_cast<std::size_t>(nonzero + n));
    for (Eigen::Index c = 0; c < n; ++c) {
      for (Eigen::Index r = 0; r < n; ++r) {
        const double a = plant.A(r, c);
        if (r == c || a != 0.0) entries.emplace_back(r, c, (r == c ? s : Complex(0.0)) - a);
      }
    }
    m.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<Complex>> lu(m);
    x = lu.solve(rhs);
  } else {
    const Eigen::MatrixXcd m = s * Eigen::MatrixXcd::Identity(n, n) - plant.A.cast<Complex>();
    x = m.partialPivLu().solve(rhs);
  }
  return plant.C.cast<Complex>() * x + s * plant.Dv.cast<Complex>() +
         (s * s) * plant.Da.cast<Complex>();
}

}  // namespace aar
