#pragma once
/// \file
/// The modal simulator's fast step: the explicit remainder of the modal model
/// (core/hose/modal_model.hpp) evaluated once per frame, at the state predicted for the middle of
/// the frame, and held over the frame, with the linear part collapsed to precomputed matrices
/// (core/solver/linear_rk.hpp; R, S of the configured implicit table, h the frame step):
///   \hat y = P y_n,   P = I + (h/2) A   (the explicit Euler half step of the linear part),
///   y_{n+1} = R(hA) y_n + h S(hA) [0; M^{-1} R_c(\hat y)]  =  \Phi y_n + \Gamma Q(\hat y),
///   \Phi = R(hA) + \Gamma [K_a^c  C^c] P,   \Gamma = h S(hA) [0; M^{-1}],
///   Q = Q_a^c(\hat q, \dot{\hat q}; v) - Q_a^c(0, 0; v_0) + Q_inertial^c + Q_contact^c,
/// where R_c = Q + K_a^c q + C^c \dot q is the remainder of the model's file comment taken with
/// a coarser Gauss rule (remainder_points) and K_a^c, C^c are that rule's own linearisation, so
/// that its linear part cancels exactly as in the model; M, K, C of A keep the model's rule.
/// The prediction misses the remainder's own part of the half frame, O(h), so the held
/// remainder errs by O(h) times its dependence on the state: the method is first order in that
/// coupling (and exact to the table's order for a remainder that does not depend on the state).
///
/// The air at the remainder's points is sampled where the hose is at the start of the frame (to
/// O(h^2): the predicted midpoint shape moved back half a frame along its velocity), with the
/// inputs of the frame, and held over it (as the other methods hold it): the free stream at the
/// actual airspeed, alpha and beta and the exit's motion (uniform along the hose), the wing-tip
/// vortices and slipstreams (smooth along the hose) at mean_field_stations Chebyshev-Lobatto
/// stations in arc length and interpolated by the polynomial through them, the receiver's bow wave
/// and the turbulence at every point (HoseEnvironment::Air otherwise:
/// core/sim/hose_environment.hpp).
///
/// A step costs one product with the velocities' rows of P and with \Phi (3n x 2n, in one pass
/// over y_n), one with \Gamma (2n x n), and the remainder and the flow fields at
/// remainder_points points. Accuracy against the ARKODE integration of the same model and against
/// the reference model: docs/validation.md §4. Valid range: as the model's; the frame step as for
/// ImexIntegrator. Building is not real-time safe; Step() is (noexcept, no allocation).

#include <array>
#include <vector>

#include "core/hose/modal_remainder.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/sim_io.hpp"
#include "core/solver/linear_rk.hpp"

namespace aar {

struct ModalHeldStepWorkspace;

/// Options of the held step (hose.integrator.remainder_points, .mean_field_stations).
struct HeldStepParams {
  int remainder_points = 20;     ///< Gauss points of the remainder's rule; 0: the model's [-]
  int mean_field_stations = 11;  ///< stations of the wake and slipstream; 0: every point [-]
  /// The products with P - I, \Phi - I and \Gamma in float (the state's increments over the
  /// step rounded, not the state), and the remainder's kinematics (the points' departures from
  /// the steady shape rounded: ModalRemainder), else double.
  bool single_precision = true;
};

/// Largest number of mean-field stations [-].
inline constexpr int kMaxMeanFieldStations = 64;

/// The immutable part of the held step for one linearisation (shareable read-only).
class ModalHeldStep {
 public:
  /// From the model, its environment (flow fields, hose exit), the integrator's step and tables
  /// and `params`. Throws std::invalid_argument for counts out of range (remainder_points in
  /// [8, kMaxQuadraturePoints] or 0, mean_field_stations in [3, kMaxMeanFieldStations] or 0) or
  /// bad tables, std::runtime_error when the operators cannot be built. Not real-time safe.
  ModalHeldStep(const ModalModel& model, const HoseEnvironment& environment,
                const ImexParams& integrator, const HeldStepParams& params);

  /// Number of states 2n [-].
  [[nodiscard]] int size() const noexcept { return 2 * n_; }
  /// Frame step h [s].
  [[nodiscard]] double dt() const noexcept { return dt_; }
  /// The model on the remainder's rule.
  [[nodiscard]] const ModalModel& remainder_model() const noexcept { return coarse_; }
  /// The remainder evaluator on that rule.
  [[nodiscard]] const ModalRemainder& remainder() const noexcept { return remainder_; }
  /// Stations of the wake and slipstream, arc length [m] (empty: at every point).
  [[nodiscard]] const std::vector<double>& stations() const noexcept { return station_s_; }
  /// \Phi (2n x 2n) [-].
  [[nodiscard]] const Eigen::MatrixXd& phi() const noexcept { return maps_.phi(); }
  /// \Gamma (2n x n) [s/kg ...].
  [[nodiscard]] const Eigen::MatrixXd& gamma() const noexcept { return maps_.gamma(); }
  /// The predictor P = I + (h/2) A (2n x 2n) [-].
  [[nodiscard]] const Eigen::MatrixXd& predictor() const noexcept { return predictor_; }
  /// One frame: y (2n, the model's (q, q dot)) <- y_{n+1} with the inputs, frame and
  /// environment state of the frame's start; `frame_loads` supplies a_origin_A, w_A, dw_A, the
  /// contact load, the density and in frame_forces (n) further generalised loads held over the
  /// frame (added to Q; its air is not read). Returns kBadInput when the turbulence state is not
  /// the flow field's, kNonFinite for a non-finite result (y unchanged either way), else kOk.
  /// Real-time safe.
  SimStatus Step(ModalHeldStepWorkspace& workspace, const SimInputs& inputs, const HoseFrame& frame,
                 const EnvironmentState& environment, const ModalLoadsInput& frame_loads,
                 double* y) const noexcept;
  /// The same frame in the steady air of the linearisation (remainder_model().steady_air()) in
  /// place of the sampled air: the step's own response to frame_loads.frame_forces, measured
  /// from rest. Real-time safe.
  SimStatus StepInSteadyAir(ModalHeldStepWorkspace& workspace, const ModalLoadsInput& frame_loads,
                            double* y) const noexcept;

  /// The air Step() gives the remainder (workspace.loads.air_A at the points, air_basket_A):
  /// at the points where the hose was at the start of the frame (workspace.remainder's
  /// predicted positions moved back half a frame along their velocities) and at the stations for
  /// the coordinates q (n) of the start; false (nothing written) when the turbulence state is not
  /// the flow field's. Real-time safe.
  bool SampleAir(ModalHeldStepWorkspace& workspace, const SimInputs& inputs, const HoseFrame& frame,
                 const EnvironmentState& environment, const double* q) const noexcept;

 private:
  // Step() with the air sampled (`sample`) or the steady air
  SimStatus Advance(ModalHeldStepWorkspace& workspace, const SimInputs* inputs,
                    const HoseFrame* frame, const EnvironmentState* environment,
                    const ModalLoadsInput& frame_loads, double* y) const noexcept;

  int n_ = 0;
  double dt_ = 0.0;
  ModalModel coarse_;          // the model on the remainder's rule
  ModalRemainder remainder_;   // its remainder evaluator
  Eigen::MatrixXd predictor_;  // P = I + (h/2) A (2n x 2n)
  HeldRemainderMaps maps_;     // Phi, Gamma
  bool single_ = true;         // the products in float
  Eigen::MatrixXf deltas_f_;   // the velocities' rows of P - I, and Phi - I (3n x 2n)
  Eigen::MatrixXf gamma_f_;    // Gamma (2n x n)
  // flow fields and geometry
  FlowFieldParams flow_;
  Vec3 r_TH_ = Vec3::Zero();  // hose exit in T [m]
  // mean-field stations: arc length, steady position and position map (3M x n) [m]
  std::vector<double> station_s_;
  std::vector<Vec3> station_r0_;
  Eigen::MatrixXd station_map_;
  Eigen::MatrixXf station_map_f_;  // the same in float (single precision)
  // interpolation from the stations to the remainder's points and the basket (n_r + 1 x M)
  Eigen::MatrixXd interpolation_;
};

/// Scratch of HeldStep, sized at construction for one ModalHeldStep.
struct ModalHeldStepWorkspace {
  /// Sized for `step`. Not real-time safe.
  explicit ModalHeldStepWorkspace(const ModalHeldStep& step);
  ModalRemainderWorkspace remainder;  ///< kinematics and loads at the predicted state
  ModalLoadsInput loads;              ///< air at the remainder's points and the frame's loads
  Eigen::VectorXd predicted;          ///< \hat y (2n) [m, rad, m/s, rad/s]
  Eigen::VectorXd next;               ///< y_{n+1} (2n)
  Eigen::VectorXd forces;             ///< Q (n) [N, N m]
  Eigen::VectorXd station_A;          ///< station displacements, x y z per station (3M) [m]
  Eigen::VectorXf station_f;          ///< the same in float (single precision) (3M) [m]
  Eigen::VectorXf q_f;                ///< q of the frame's start in float (n) [m, rad]
  /// The wake and slipstream at the stations in A, one row per station (M x 3) [m/s].
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxMeanFieldStations, 3> mean_A;
  Eigen::VectorXf state_f;   ///< y_n in float (2n)
  Eigen::VectorXf forces_f;  ///< Q in float (n)
  Eigen::VectorXf delta_f;   ///< the increments of the prediction and of the step (4n)
  /// A vector over the points and the basket (n_r + 1).
  using FlowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFlowPoints, 1>;
  std::array<FlowVector, 3> start_A;           ///< where they were at the frame's start, A [m]
  std::array<FlowVector, 3> air_A;             ///< the air there, A [m/s]
  std::array<Vec3, kMaxFlowPoints> p_T{};      ///< the points in T (mean field at every point) [m]
  std::array<Vec3, kMaxFlowPoints> term_T{};   ///< one flow term there (T, R or G axes) [m/s]
  std::array<Vec3, kMaxFlowPoints> scratch{};  ///< the points in the receiver's frame R [m]
  std::array<double, kMaxFlowPoints> distance{};        ///< distances aft of the gust reference [m]
  std::array<Vec3, kMaxMeanFieldStations> station_T{};  ///< stations in T (M) [m]
  std::array<Vec3, kMaxMeanFieldStations> mean_T{};     ///< wake and slipstream there, T [m/s]
};

}  // namespace aar
