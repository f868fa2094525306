#include "core/sim/relinearising_simulator.hpp"

#include <cmath>
#include <ctime>
#include <exception>
#include <utility>

namespace aar {
namespace {

/// Processor time of the calling (stepping) thread [s], the clock of RunScenario's step times.
double ThreadCpuSeconds() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

RelinearisingSimulator::RelinearisingSimulator(const HoseSimParams& params)
    : RelinearisingSimulator(
          params,
          std::make_shared<const ModalSimModel>(params, ConfiguredLinearisationPoint(params)),
          params.environment.flow.turbulence.params().seed) {}

RelinearisingSimulator::RelinearisingSimulator(const HoseSimParams& params,
                                               std::shared_ptr<const ModalSimModel> start,
                                               std::uint64_t turbulence_seed)
    : params_(params),
      start_(std::move(start)),
      turbulence_seed_(turbulence_seed),
      active_(std::make_unique<ModalSimulator>(start_, turbulence_seed_)) {}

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
  const double start = ThreadCpuSeconds();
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
  rebuild_cpu_s_ += ThreadCpuSeconds() - start;
  return status;
}

void RelinearisingSimulator::Reset() {
  active_ = std::make_unique<ModalSimulator>(start_, turbulence_seed_);
  relinearisations_ = 0;
  failed_rebuilds_ = 0;
  last_swap_frame_ = 0;
  rebuild_cpu_s_ = 0.0;
}

}  // namespace aar
