#pragma once
/// \file
/// The two hose models linearised about their steady states in state-space form, with their
/// natural modes and their transfer functions from the motion of the hose exit.
///
/// Input: the exit's displacement h = (h_y, h_z) relative to still air, sway along y_A and heave
/// along z_A (down) of the air-relative frame A (core/common/frames.hpp). Frame A moves with the
/// exit and does not turn, so h enters twice: every point of hose and basket feels the apparent
/// load -m \ddot h of the accelerating frame, and the air meets every point at the steady air
/// minus \dot h (the exit's velocity relative to the air). With x the model's state,
///   \dot x = A x + B_v \dot h + B_a \ddot h,   y = C x + D_v \dot h + D_a \ddot h,
/// and for h = \hat h e^{i\omega t} the transfer function per metre of exit motion is
///   G(i\omega) = C (i\omega - A)^{-1} (i\omega B_v - \omega^2 B_a) + i\omega D_v - \omega^2 D_a.
/// Outputs y: the coupling point's displacement from its steady position relative to the exit,
/// in A (trail axis x, lateral y, drop z) [m], and the tension at the root [N].
///
/// The modal plant (core/hose/modal_model.hpp): x = (q, q dot), A its FirstOrderMatrix(); B, C, D
/// by central differences of its accelerations and its force-balance root tension
/// (ModalModel::AccelerationsAndRootTension) in the perturbed air and frame motion. The reference
/// plant (core/hose/reference_model.hpp): x its state y = (x_i, v_i, x_D, omega), A, B by central
/// differences of Derivative() at its static equilibrium, C of the coupling node and of
/// RootTension() (EA times the strain of the first segments and their Kelvin-Voigt rate,
/// extrapolated to the root), D = 0. The reference's state carries the basket axis as a 3-vector
/// of unit length and the angular velocity with its component along the axis removed: two
/// directions of x that do not move (eigenvalue 0), which Modes() leaves out and which no input
/// excites.
///
/// Valid for small motions about the steady state (the linearisation of both models). Building a
/// plant, its modes and its responses allocate: none of this is real-time safe.

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "core/hose/modal_model.hpp"
#include "core/hose/reference_model.hpp"

namespace aar {

/// Number of inputs of a plant: exit sway and heave [-].
inline constexpr int kPlantInputs = 2;
/// Number of outputs of a plant: the coupling point's x, y, z in A and the root tension [-].
inline constexpr int kPlantOutputs = 4;
/// Index of the root tension among the outputs [-].
inline constexpr int kPlantTension = 3;

/// A linearised hose model in state-space form (see the file comment).
struct LinearPlant {
  Eigen::MatrixXd A;   ///< state matrix (n x n) [1/s, ...]
  Eigen::MatrixXd Bv;  ///< input of the exit velocity, columns sway, heave (n x 2)
  Eigen::MatrixXd Ba;  ///< input of the exit acceleration (n x 2)
  Eigen::MatrixXd C;   ///< outputs (4 x n) [m, N per unit state]
  Eigen::MatrixXd Dv;  ///< feedthrough of the exit velocity (4 x 2) [s, N s/m]
  Eigen::MatrixXd Da;  ///< feedthrough of the exit acceleration (4 x 2) [s^2, N s^2/m]
  /// Kinetic-energy weight of each state for sorting modes into planes: mass of the
  /// displacement states, 0 for the rates (n) [kg, kg m^2].
  Eigen::VectorXd weight;
  /// 1 for the states of motion out of the steady plane (lateral displacements and their rates,
  /// the basket's yaw and its rate), 0 otherwise (n) [-].
  Eigen::VectorXd lateral;
};

/// Where the exit's velocity relative to the air enters B_v and D_v (the file comment's input
/// is kHoseAndBasket; the others take parts of it apart).
enum class RelativeWind {
  kHoseAndBasket,  ///< still air: the exit's motion changes the relative wind everywhere
  kHose,           ///< only along the hose (the basket's relative wind left steady)
  kBasket,         ///< only at the basket
  kNone,           ///< the air moves with the exit (as in a scenario's gust): inertia only
};

/// The modal model's plant. Not real-time safe.
LinearPlant ModalPlant(const ModalModel& model, RelativeWind wind = RelativeWind::kHoseAndBasket);

/// The reference model's plant at its static equilibrium `y_eq` (ReferenceModel layout) in the
/// steady air and density of `steady` (no frame motion). Not real-time safe.
LinearPlant ReferencePlant(const ReferenceModel& model, const std::vector<double>& y_eq,
                           const ReferenceLoadsInput& steady,
                           RelativeWind wind = RelativeWind::kHoseAndBasket);

/// A natural mode of a plant.
struct PlantMode {
  double frequency_hz = 0.0;   ///< undamped natural frequency |lambda| / (2 pi) [Hz]
  double damping_ratio = 0.0;  ///< -Re(lambda) / |lambda| [-]
  bool lateral = false;        ///< most of its kinetic energy is out of the steady plane
};

/// The oscillatory modes (one of each conjugate pair, |lambda| above 1e-6 rad/s) of a plant,
/// lowest first. A plant whose lateral and in-plane states do not couple (a planar steady shape:
/// A has no entry between the two sets above 1e-12 of its largest) is solved as two blocks
/// (eigenvalues only, the plane from the block); otherwise the plane of each mode is where the
/// larger part of its weighted displacement is. Not real-time safe.
std::vector<PlantMode> Modes(const LinearPlant& plant);

/// G(i omega) of the file comment at angular frequency `omega` [rad/s]: rows the outputs, columns
/// sway and heave [m/m, N/m]. Not real-time safe.
Eigen::Matrix<std::complex<double>, kPlantOutputs, kPlantInputs> FrequencyResponse(
    const LinearPlant& plant, double omega);

}  // namespace aar
