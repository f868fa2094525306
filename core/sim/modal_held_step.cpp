#include "core/sim/modal_held_step.hpp"

#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>

namespace aar {
namespace {

/// The model on `points` Gauss points (the model itself for 0 or its own count).
ModalModel RemainderModel(const ModalModel& model, int points) {
  if (points == 0 || points == model.points()) return model;
  if (points < 8 || points > kMaxQuadraturePoints) {
    throw std::invalid_argument("held step: remainder_points = " + std::to_string(points) +
                                " is outside [8, " + std::to_string(kMaxQuadraturePoints) + "]");
  }
  ModalModelParams p = model.params();
  p.quadrature_points = points;
  return ModalModel(p, model.steady());
}

/// I + (h/2) A: the explicit Euler half step of the linear part.
Eigen::MatrixXd EulerHalfStep(const ModalModel& model, const ImexParams& integrator) {
  const Eigen::MatrixXd a = model.FirstOrderMatrix();
  return Eigen::MatrixXd::Identity(a.rows(), a.cols()) + 0.5 * integrator.dt * a;
}

/// E = [0; M^-1] (2n x n): where the generalised forces act on y = (q, q dot).
Eigen::MatrixXd ForceInput(const ModalModel& model) {
  const int n = model.size();
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(2 * n, n);
  e.bottomRows(n) = model.mass_inverse();
  return e;
}

/// [K_a^c  C^c] P (n x 2n): the remainder's linear part at the predicted state.
Eigen::MatrixXd LinearPartAtPrediction(const ModalModel& coarse, const Eigen::MatrixXd& predictor) {
  const int n = coarse.size();
  Eigen::MatrixXd f(n, 2 * n);
  f.leftCols(n) = coarse.aero_stiffness();
  f.rightCols(n) = coarse.damping();
  return f * predictor;
}

/// Chebyshev-Lobatto stations on [0, L]: L/2 (1 - cos(pi m / (M - 1))), m = 0 .. M-1 [m].
std::vector<double> LobattoStations(int count, double length) {
  std::vector<double> s(static_cast<std::size_t>(count));
  for (int m = 0; m < count; ++m) {
    s[static_cast<std::size_t>(m)] =
        0.5 * length * (1.0 - std::cos(std::numbers::pi * m / (count - 1)));
  }
  s.front() = 0.0;
  s.back() = length;
  return s;
}

/// Weight of node j in the polynomial through the nodes `x`, at `at` (exactly 1 and 0 at a
/// node).
double LagrangeWeight(const std::vector<double>& x, std::size_t j, double at) {
  double l = 1.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (k != j) l *= (at - x[k]) / (x[j] - x[k]);
  }
  return l;
}

}  // namespace

ModalHeldStep::ModalHeldStep(const ModalModel& model, const HoseEnvironment& environment,
                             const ImexParams& integrator, const HeldStepParams& params)
    : n_(model.size()),
      dt_(integrator.dt),
      coarse_(RemainderModel(model, params.remainder_points)),
      remainder_(coarse_, params.single_precision),
      predictor_(EulerHalfStep(model, integrator)),
      maps_(LinearRkOperators(model.FirstOrderMatrix(), integrator), ForceInput(model),
            LinearPartAtPrediction(coarse_, predictor_)),
      single_(params.single_precision),
      flow_(environment.flow()),
      r_TH_(environment.exit_T()) {
  if (single_) {
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(2 * n_, 2 * n_);
    // the velocities' rows of (h/2) A and Phi - I: both products with y_n in one pass over it
    // (the coordinates' rows of (h/2) A are (h/2) I, applied in double)
    deltas_f_.resize(3 * n_, 2 * n_);
    deltas_f_.topRows(n_) = (predictor_ - identity).bottomRows(n_).cast<float>();
    deltas_f_.bottomRows(2 * n_) = (maps_.phi() - identity).cast<float>();
    gamma_f_ = maps_.gamma().cast<float>();
  }
  const int stations = params.mean_field_stations;
  if (stations == 0) return;
  if (stations < 3 || stations > kMaxMeanFieldStations) {
    throw std::invalid_argument("held step: mean_field_stations = " + std::to_string(stations) +
                                " is outside [3, " + std::to_string(kMaxMeanFieldStations) + "]");
  }
  const double length = model.length();
  station_s_ = LobattoStations(stations, length);
  station_r0_.resize(station_s_.size());
  station_map_ = Eigen::MatrixXd::Zero(3 * stations, n_);
  for (int m = 0; m < stations; ++m) {
    const double s = station_s_[static_cast<std::size_t>(m)];
    station_r0_[static_cast<std::size_t>(m)] = model.SteadyPoint(s);
    // ModalModel::PointAt: r_0(s) + sum_d sum_k q_{d,k} [B_{d,k}(s/L) e_d(s) + U_{d,k}(s) e_t(s)]
    // (U = 0 for d = t and without companions)
    const Vec3 e_t = model.FrameVector(0, s);
    for (int d = 0; d < 3; ++d) {
      const Vec3 e = model.FrameVector(d, s);
      for (int k = 0; k < model.functions()[static_cast<std::size_t>(d)]; ++k) {
        station_map_.block<3, 1>(3 * m, model.DirectionOffset(d) + k) =
            model.BasisValue(d, k, s / length) * e + model.Companion(d, k, s) * e_t;
      }
    }
  }
  if (single_) station_map_f_ = station_map_.cast<float>();
  const int points = coarse_.points();
  interpolation_.resize(points + 1, stations);
  for (int i = 0; i <= points; ++i) {
    const double s = i < points ? coarse_.ArcLength(i) : length;
    for (int m = 0; m < stations; ++m) {
      interpolation_(i, m) = LagrangeWeight(station_s_, static_cast<std::size_t>(m), s);
    }
  }
}

ModalHeldStepWorkspace::ModalHeldStepWorkspace(const ModalHeldStep& step)
    : predicted(Eigen::VectorXd::Zero(step.size())),
      next(Eigen::VectorXd::Zero(step.size())),
      forces(Eigen::VectorXd::Zero(step.size() / 2)),
      station_A(Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(step.stations().size()))),
      station_f(Eigen::VectorXf::Zero(3 * static_cast<Eigen::Index>(step.stations().size()))),
      q_f(Eigen::VectorXf::Zero(step.size() / 2)),
      state_f(Eigen::VectorXf::Zero(step.size())),
      forces_f(Eigen::VectorXf::Zero(step.size() / 2)),
      delta_f(Eigen::VectorXf::Zero(3 * step.size() / 2)) {
  loads = step.remainder_model().steady_air();
}

bool ModalHeldStep::SampleAir(ModalHeldStepWorkspace& ws, const SimInputs& inputs,
                              const HoseFrame& frame, const EnvironmentState& environment,
                              const double* q) const noexcept {
  const bool turbulence = flow_.turbulence_enabled;
  if (turbulence && environment.turbulence.history.size() != flow_.turbulence.history_size()) {
    return false;
  }
  const int points = coarse_.points();
  const int count = points + 1;  // the points and the basket
  const auto ucount = static_cast<std::size_t>(count);
  const AircraftKinematics& t = inputs.tanker;
  const FreeStreamAxes axes = MakeFreeStreamAxes(t.alpha_rad, t.beta_rad, t.q_WB);
  const Mat3& R_TA = frame.R_TA;
  const Mat3 R_AT = R_TA.transpose();

  // where the hose was at the start of the frame, per component in A: the predicted middle of
  // the frame moved back half a frame along its velocity (the start to O(h^2 r''), 1e-4 m per
  // m/s^2 at h = 10 ms); the basket last
  const ModalRemainderWorkspace& rw = ws.remainder;
  const double back = 0.5 * dt_;
  for (int c = 0; c < 3; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    ws.start_A[cc].resize(count);
    ws.start_A[cc].head(points) = rw.r[cc] - back * rw.r_dot[cc];
    ws.start_A[cc](points) = rw.x0[c] - back * rw.x0_dot[c];
  }

  // the free stream at the actual airspeed, alpha and beta and the exit's motion: the same at
  // every point (the air relative to A's translating origin, in A, as HoseEnvironment::Air)
  // -V (cos a cos b, sin b, sin a cos b) of HoseEnvironment::Air, which is V x_S
  const Vec3 free_T = t.true_airspeed_mps * axes.x_S_T;
  const Vec3 exit_motion_A = frame.R_WA.transpose() * (frame.v_WH - t.v_WB);
  const Vec3 uniform_A = R_AT * free_T - exit_motion_A;
  for (int c = 0; c < 3; ++c) {
    ws.air_A[static_cast<std::size_t>(c)].setConstant(count, uniform_A[c]);
  }
  auto start = [&](std::size_t k) {
    const auto i = static_cast<Eigen::Index>(k);
    return Vec3(ws.start_A[0](i), ws.start_A[1](i), ws.start_A[2](i));
  };
  auto add = [&](std::size_t k, const Vec3& v) {
    const auto i = static_cast<Eigen::Index>(k);
    for (int c = 0; c < 3; ++c) ws.air_A[static_cast<std::size_t>(c)](i) += v[c];
  };

  // wing-tip vortices and slipstreams: at the stations and interpolated, or at every point
  if (flow_.tanker_wake_enabled || flow_.slipstream_enabled) {
    const bool at_stations = !station_s_.empty();
    const std::size_t m_count = at_stations ? station_s_.size() : ucount;
    if (at_stations) {
      if (single_) {
        ws.q_f = Eigen::Map<const Eigen::VectorXd>(q, n_).cast<float>();
        ws.station_f.noalias() = station_map_f_ * ws.q_f;
        ws.station_A = ws.station_f.cast<double>();
      } else {
        ws.station_A.noalias() = station_map_ * Eigen::Map<const Eigen::VectorXd>(q, n_);
      }
      for (std::size_t m = 0; m < m_count; ++m) {
        const Vec3 p_A = station_r0_[m] + ws.station_A.segment<3>(3 * static_cast<Eigen::Index>(m));
        ws.station_T[m] = r_TH_ + R_TA * p_A;
      }
    } else {
      for (std::size_t k = 0; k < ucount; ++k) ws.p_T[k] = r_TH_ + R_TA * start(k);
    }
    const std::span<const Vec3> where(at_stations ? ws.station_T.data() : ws.p_T.data(), m_count);
    const std::span<Vec3> mean(at_stations ? ws.mean_T.data() : ws.term_T.data(), m_count);
    if (flow_.slipstream_enabled) {
      SlipstreamVelocities(flow_.slipstream, axes, where, mean);
    } else {
      for (Vec3& v : mean) v.setZero();
    }
    if (flow_.tanker_wake_enabled) {
      for (std::size_t m = 0; m < m_count; ++m) {
        mean[m] += WakeVortexVelocity(flow_.tanker_wake, where[m], axes.x_S_T, axes.z_S_T);
      }
    }
    if (at_stations) {
      // the polynomial through the stations, per component: (n_r + 1 x M) (M), the stations'
      // air turned into A once
      const auto stations = static_cast<Eigen::Index>(m_count);
      ws.mean_A.resize(stations, 3);
      for (Eigen::Index m = 0; m < stations; ++m) {
        ws.mean_A.row(m) = (R_AT * mean[static_cast<std::size_t>(m)]).transpose();
      }
      for (int c = 0; c < 3; ++c) {
        ws.air_A[static_cast<std::size_t>(c)].noalias() += interpolation_ * ws.mean_A.col(c);
      }
    } else {
      for (std::size_t k = 0; k < ucount; ++k) add(k, R_AT * mean[k]);
    }
  }

  // the receiver's bow wave: into R, look up, back into A
  if (flow_.bow_wave_enabled && flow_.receiver_table && inputs.receiver_present) {
    const AircraftKinematics& r = inputs.receiver;
    const Quat q_TW = t.q_WB.conjugate();
    const Vec3 p_TR = q_TW * (r.p_WB - t.p_WB);
    const Mat3 R_TR = (q_TW * r.q_WB).normalized().toRotationMatrix();
    const Mat3 R_RA = R_TR.transpose() * R_TA;
    const Vec3 exit_R = R_TR.transpose() * (r_TH_ - p_TR);
    for (std::size_t k = 0; k < ucount; ++k) ws.scratch[k] = R_RA * start(k) + exit_R;
    flow_.receiver_table->Increments_R(std::span<const Vec3>(ws.scratch.data(), ucount),
                                       r.true_airspeed_mps, r.alpha_rad, r.beta_rad,
                                       std::span<Vec3>(ws.term_T.data(), ucount));
    const Mat3 R_AR = R_RA.transpose();
    for (std::size_t k = 0; k < ucount; ++k) {
      if (ws.term_T[k] != Vec3::Zero()) add(k, R_AR * ws.term_T[k]);
    }
  }

  // the gust, frozen along the free stream: flight-path axes G = (-x_S, -y_S, z_S), in A
  if (turbulence) {
    const Vec3 x_A = R_AT * axes.x_S_T;
    const Vec3 y_A = R_AT * axes.y_S_T;
    const Vec3 z_A = R_AT * axes.z_S_T;
    const double aft_of_exit = (r_TH_ - flow_.turbulence_reference_T).dot(axes.x_S_T);
    Eigen::Map<Eigen::ArrayXd> aft(ws.distance.data(), count);
    aft = aft_of_exit + x_A.x() * ws.start_A[0].array() + x_A.y() * ws.start_A[1].array() +
          x_A.z() * ws.start_A[2].array();
    flow_.turbulence.GustsAft(environment.turbulence,
                              std::span<const double>(ws.distance.data(), ucount),
                              std::span<Vec3>(ws.term_T.data(), ucount));
    for (std::size_t k = 0; k < ucount; ++k) {
      const Vec3& g = ws.term_T[k];
      add(k, -g.x() * x_A - g.y() * y_A + g.z() * z_A);
    }
  }

  for (int i = 0; i <= points; ++i) {
    const Vec3 a(ws.air_A[0](i), ws.air_A[1](i), ws.air_A[2](i));
    if (i < points) {
      ws.loads.air_A[static_cast<std::size_t>(i)] = a;
    } else {
      ws.loads.air_basket_A = a;
    }
  }
  return true;
}

SimStatus ModalHeldStep::Step(ModalHeldStepWorkspace& ws, const SimInputs& inputs,
                              const HoseFrame& frame, const EnvironmentState& environment,
                              const ModalLoadsInput& frame_loads, double* y) const noexcept {
  return Advance(ws, &inputs, &frame, &environment, frame_loads, y);
}

SimStatus ModalHeldStep::StepInSteadyAir(ModalHeldStepWorkspace& ws,
                                         const ModalLoadsInput& frame_loads,
                                         double* y) const noexcept {
  const ModalLoadsInput& steady = coarse_.steady_air();
  ws.loads.air_A = steady.air_A;
  ws.loads.air_basket_A = steady.air_basket_A;
  return Advance(ws, nullptr, nullptr, nullptr, frame_loads, y);
}

SimStatus ModalHeldStep::Advance(ModalHeldStepWorkspace& ws, const SimInputs* inputs,
                                 const HoseFrame* frame, const EnvironmentState* environment,
                                 const ModalLoadsInput& frame_loads, double* y) const noexcept {
  const Eigen::Map<const Eigen::VectorXd> yv(y, 2 * n_);
  ModalLoadsInput& loads = ws.loads;
  loads.a_origin_A = frame_loads.a_origin_A;
  loads.w_A = frame_loads.w_A;
  loads.dw_A = frame_loads.dw_A;
  loads.contact_force_A = frame_loads.contact_force_A;
  loads.contact_point_A = frame_loads.contact_point_A;
  loads.density = frame_loads.density;
  // the state in the middle of the frame without the remainder, and the hose there
  if (single_) {
    ws.state_f = yv.cast<float>();
    ws.delta_f.noalias() = deltas_f_ * ws.state_f;
    ws.predicted.head(n_) = yv.head(n_) + (0.5 * dt_) * yv.tail(n_);
    ws.predicted.tail(n_) = yv.tail(n_) + ws.delta_f.head(n_).cast<double>();
  } else {
    ws.predicted.noalias() = predictor_ * yv;
  }
  remainder_.Kinematics(ws.predicted.data(), ws.predicted.data() + n_, ws.remainder);
  // the air along the hose as it is at the start of the frame, held over the frame
  if (inputs != nullptr && !SampleAir(ws, *inputs, *frame, *environment, y)) {
    return SimStatus::kBadInput;
  }
  // the remainder without its linear part (folded into Phi), held over the frame, and the
  // caller's loads
  remainder_.Forces(ws.remainder, loads, true, ws.forces.data());
  ws.forces += frame_loads.frame_forces.head(n_);
  if (single_) {
    ws.forces_f = ws.forces.cast<float>();
    auto step_delta = ws.delta_f.tail(2 * n_);
    step_delta.noalias() += gamma_f_ * ws.forces_f;
    ws.next = yv + step_delta.cast<double>();
  } else {
    ws.next.noalias() = maps_.phi() * yv;
    ws.next.noalias() += maps_.gamma() * ws.forces;
  }
  if (!ws.next.allFinite()) return SimStatus::kNonFinite;
  Eigen::Map<Eigen::VectorXd>(y, 2 * n_) = ws.next;
  return SimStatus::kOk;
}

}  // namespace aar
