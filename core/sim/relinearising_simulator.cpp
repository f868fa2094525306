#include "core/sim/relinearising_simulator.hpp"

#include <cmath>
#include <ctime>
#include <exception>

namespace aar {

RelinearisingSimulator::RelinearisingSimulator(const HoseSimParams& params)
    : params_(params), active_(std::make_unique<ModalSimulator>(params)) {}

std::uint64_t RelinearisationIntervalFrames(const RelinearisationParams& params,
                                            double dt_s) noexcept {
  return static_cast<std::uint64_t>(std::llround(params.min_interval_s / dt_s));
}

bool RelinearisationDue(const ModalSimulator& sim, std::uint64_t last_swap_frame,
                        const RelinearisationParams& params) noexcept {
  if (sim.outputs().frame - last_swap_frame < RelinearisationIntervalFrames(params, sim.dt())) {
    return false;
  }
  return NeedsRelinearisation(sim.point(), sim.MeasuredLinearisationPoint(), params);
}

std::uint64_t RelinearisingSimulator::MinIntervalFrames() const noexcept {
  return RelinearisationIntervalFrames(params_.relinearisation, active_->dt());
}

SimStatus RelinearisingSimulator::Step(const SimInputs& inputs) noexcept {
  const SimStatus status = active_->Step(inputs);
  if (status != SimStatus::kOk) return status;
  if (!RelinearisationDue(*active_, last_swap_frame_, params_.relinearisation)) return status;
  const std::uint64_t frame = active_->outputs().frame;
  const LinearisationPoint measured = active_->MeasuredLinearisationPoint();
  const std::clock_t start = std::clock();
  try {
    auto next =
        std::make_unique<ModalSimulator>(params_, measured, active_->description().revision + 1);
    next->AdoptState(*active_);
    active_ = std::move(next);
    ++relinearisations_;
    last_swap_frame_ = frame;
  } catch (const std::exception&) {
    // no equilibrium at the measured point: keep the running model, try again after the interval
    ++failed_rebuilds_;
    last_swap_frame_ = frame;
  }
  rebuild_cpu_s_ += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  return status;
}

void RelinearisingSimulator::Reset() {
  active_ = std::make_unique<ModalSimulator>(params_);
  relinearisations_ = 0;
  failed_rebuilds_ = 0;
  last_swap_frame_ = 0;
  rebuild_cpu_s_ = 0.0;
}

}  // namespace aar
