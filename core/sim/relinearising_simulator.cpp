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

void RestartTrigger(RelinearisationTrigger& trigger, std::uint64_t frame) noexcept {
  trigger.last_swap_frame = frame;
  trigger.armed = false;
  trigger.armed_since_frame = frame;
}

bool AdvanceTrigger(RelinearisationTrigger& trigger, double departure, std::uint64_t frame,
                    const RelinearisationParams& params, double dt_s) noexcept {
  if (departure >= 1.0) {
    if (!trigger.armed) {
      trigger.armed = true;
      trigger.armed_since_frame = frame;
    }
  } else if (!(departure >= params.release_fraction)) {
    trigger.armed = false;
  }
  if (!trigger.armed) return false;
  if (frame - trigger.last_swap_frame < RelinearisationIntervalFrames(params, dt_s)) return false;
  const auto hold = static_cast<std::uint64_t>(std::llround(params.hold_s / dt_s));
  // a new hose length is a command, not a measurement: no hold
  return std::isinf(departure) || frame - trigger.armed_since_frame >= hold;
}

bool RelinearisationDue(const ModalSimulator& sim, RelinearisationTrigger& trigger,
                        const RelinearisationParams& params) noexcept {
  const bool due = AdvanceTrigger(
      trigger, RelinearisationDeparture(sim.point(), sim.MeasuredLinearisationPoint(), params),
      sim.outputs().frame, params, sim.dt());
  // while docking holds the hose the trigger keeps its state; the swap follows the release
  return due && !DockingEngaged(sim.state());
}

std::uint64_t RelinearisingSimulator::MinIntervalFrames() const noexcept {
  return RelinearisationIntervalFrames(params_.relinearisation, active_->dt());
}

SimStatus RelinearisingSimulator::Step(const SimInputs& inputs) noexcept {
  const SimStatus status = active_->Step(inputs);
  if (status != SimStatus::kOk) return status;
  if (!RelinearisationDue(*active_, trigger_, params_.relinearisation)) return status;
  const std::uint64_t frame = active_->outputs().frame;
  const LinearisationPoint measured = active_->MeasuredLinearisationPoint();
  const double start = ThreadCpuSeconds();
  try {
    auto next =
        std::make_unique<ModalSimulator>(params_, measured, active_->description().revision + 1);
    next->AdoptState(*active_);
    active_ = std::move(next);
    ++relinearisations_;
    RestartTrigger(trigger_, frame);
  } catch (const std::exception&) {
    // no equilibrium at the measured point: keep the running model, try again after the interval
    ++failed_rebuilds_;
    RestartTrigger(trigger_, frame);
  }
  rebuild_cpu_s_ += ThreadCpuSeconds() - start;
  return status;
}

void RelinearisingSimulator::Reset() {
  active_ = std::make_unique<ModalSimulator>(start_, turbulence_seed_);
  relinearisations_ = 0;
  failed_rebuilds_ = 0;
  trigger_ = RelinearisationTrigger{};
  rebuild_cpu_s_ = 0.0;
}

}  // namespace aar
