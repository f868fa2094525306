#include "node/loop/modal_host.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/sim/relinearising_simulator.hpp"
#include "node/loop/parameter_load.hpp"

namespace aar::node {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::int64_t kWorkerWaitNs = 100'000'000;  // re-check stop while idle [ns]
constexpr std::int64_t kStopCheckNs = 100'000'000;   // a lock-step wait re-checks stop [ns]

timespec RealtimeIn(std::int64_t ns) noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  const std::int64_t total = static_cast<std::int64_t>(ts.tv_nsec) + ns;
  ts.tv_sec += static_cast<time_t>(total / kNsPerS);
  ts.tv_nsec = static_cast<long>(total % kNsPerS);
  return ts;
}

}  // namespace

struct ModalHost::Built {
  std::unique_ptr<ModalSimulator> sim;      // null: the build failed
  ModalSimState steady;                     // its state right after construction
  RequestKind kind = RequestKind::kFlight;  // what it was built for
};

ModalHost::ModalHost(const Config& config, double parameter_build_limit_s)
    : config_(config),
      params_(HoseSimParamsFromConfig(config)),
      parameter_build_limit_(parameter_build_limit_s),
      rule_(params_.relinearisation),
      lockstep_(config.node.timing == TimingMode::kLockstep),
      max_hose_length_m_(config.hose.length_m),
      reel_step_m_(config.node.reel_step_m),
      reel_target_m_(config.hose.length_m) {
  std::unique_ptr<Built> built = std::make_unique<Built>();
  built->sim = std::make_unique<ModalSimulator>(params_);
  built->steady = built->sim->MakeState();
  built->sim->Snapshot(built->steady);
  reel_interval_frames_ = static_cast<std::uint64_t>(
      std::llround(config.node.reel_step_m / config.node.reel_speed_mps / built->sim->dt()));
  active_ = built.release();
  sem_init(&work_posted_, 0, 0);
  sem_init(&ready_posted_, 0, 0);
  worker_ = std::jthread([this](const std::stop_token& stop) { WorkerMain(stop); });
}

void ModalHost::StopWorker() {
  if (!worker_.joinable()) return;
  worker_.request_stop();
  sem_post(&work_posted_);
  worker_.join();
}

ModalHost::~ModalHost() {
  StopWorker();
  Built* b = nullptr;
  while (ready_.TryPop(b)) delete b;
  while (retired_.TryPop(b)) delete b;
  delete active_;
  sem_destroy(&work_posted_);
  sem_destroy(&ready_posted_);
}

void ModalHost::SetModelPublisher(ModelPublisher publisher) { publisher_ = std::move(publisher); }

RealTimeSimulator& ModalHost::active() noexcept { return *active_->sim; }

const ModalSimulator& ModalHost::simulator() const noexcept { return *active_->sim; }

bool ModalHost::Submit(const Request& request) noexcept {
  if (!requests_.TryPush(request)) return false;
  outstanding_ = true;
  sem_post(&work_posted_);
  return true;
}

void ModalHost::Swap(Built* built) noexcept {
  outstanding_ = false;
  RestartTrigger(trigger_, active_->sim->outputs().frame);
  if (built->kind == RequestKind::kParameters) {
    parameters_in_flight_ = false;
    outcome_ready_ = true;
    outcome_accepted_ = built->sim != nullptr;
    if (built->sim == nullptr) refused_parameters_.fetch_add(1, std::memory_order_relaxed);
  }
  if (built->sim == nullptr) {
    failures_.fetch_add(1, std::memory_order_relaxed);
    if (retired_.TryPush(built)) sem_post(&work_posted_);
    return;
  }
  built->sim->AdoptState(*active_->sim);
  Built* old = active_;
  active_ = built;
  swaps_.fetch_add(1, std::memory_order_relaxed);
  // the retired ring holds more than can ever be outstanding (one request at a time)
  if (retired_.TryPush(old)) sem_post(&work_posted_);
}

void ModalHost::AfterStep(SimStatus status) noexcept {
  Built* built = nullptr;
  if (outstanding_ && ready_.TryPop(built)) Swap(built);
  if (outstanding_) return;
  const ModalSimulator& sim = *active_->sim;
  Request r;
  r.point = sim.MeasuredLinearisationPoint();  // every request: this frame's flight condition
  bool submitted = false;
  const double length_m = sim.point().hose_length_m;
  if (pending_parameters_) {
    pending_parameters_ = false;
    r.kind = RequestKind::kParameters;
    r.parameters = pending_text_;
    submitted = Submit(r);
  } else if (reel_target_m_ != length_m && !DockingEngaged(sim.state()) &&
             sim.outputs().frame - last_reel_frame_ >= reel_interval_frames_) {
    // the reel: one step of at most reel_step_m toward the target per reel interval (a new
    // length is a new model: it waits, as a re-linearisation does, while docking holds the hose)
    const double step = std::min(reel_step_m_, std::abs(reel_target_m_ - length_m));
    r.kind = RequestKind::kLength;
    r.point.hose_length_m = length_m + std::copysign(step, reel_target_m_ - length_m);
    last_reel_frame_ = sim.outputs().frame;
    submitted = Submit(r);
  } else if (status == SimStatus::kOk && RelinearisationDue(sim, trigger_, rule_)) {
    r.kind = RequestKind::kFlight;
    submitted = Submit(r);
  }
  if (!submitted || !lockstep_) return;
  // lock-step: the swap falls on this frame, as offline, however long the build takes; only a
  // stop ends the wait (the run is over then)
  while (true) {
    const timespec until = RealtimeIn(kStopCheckNs);
    if (sem_timedwait(&ready_posted_, &until) == 0) break;
    if (watched_stop_ != nullptr && watched_stop_->load(std::memory_order_relaxed)) return;
  }
  if (ready_.TryPop(built)) Swap(built);
}

bool ModalHost::TakeQueuedOutcome(bool& accepted) noexcept {
  if (!outcome_ready_) return false;
  outcome_ready_ = false;
  accepted = outcome_accepted_;
  return true;
}

CommandOutcome ModalHost::ResetToSteady() noexcept {
  ModalSimulator& sim = *active_->sim;
  ModalSimState& steady = active_->steady;
  steady.time_s = sim.outputs().sim_time_s;
  steady.frame = sim.outputs().frame;
  sim.Restore(steady);
  return CommandOutcome::kDone;
}

CommandOutcome ModalHost::SetHoseLength(double length_m) noexcept {
  if (!(length_m >= kMinHoseLength_m && length_m <= max_hose_length_m_)) {
    return CommandOutcome::kRejected;
  }
  reel_target_m_ = length_m;  // the reel moves toward it from the next step on
  return CommandOutcome::kDone;
}

CommandOutcome ModalHost::LoadParameters(const char* text, std::size_t size) noexcept {
  // one parameter command at a time, and only a well-formed one on the in-flight list
  ParameterSet set;
  if (parameters_in_flight_ || size > pending_text_.size() ||
      ParseParameterText(text, size, set) != nullptr) {
    refused_parameters_.fetch_add(1, std::memory_order_relaxed);
    return CommandOutcome::kRejected;
  }
  std::size_t i = 0;
  for (; i < size && text[i] != '\0'; ++i) pending_text_[i] = text[i];
  pending_text_[i] = '\0';
  pending_parameters_ = true;
  parameters_in_flight_ = true;
  return CommandOutcome::kQueued;
}

std::unique_ptr<ModalHost::Built> ModalHost::Build(const Request& request, std::uint32_t revision) {
  auto built = std::make_unique<Built>();
  built->kind = request.kind;
  const auto start = std::chrono::steady_clock::now();
  try {
    if (before_build_) before_build_();
    const bool parameters = request.kind == RequestKind::kParameters;
    Config config = parameters ? ApplyParameterText(config_, request.parameters.data()) : config_;
    // the receiver's table stays the one loaded at start-up (no parameter names a file)
    HoseSimParams params =
        parameters ? HoseSimParamsFromConfig(config, params_.environment.flow.receiver_table)
                   : params_;
    built->sim = std::make_unique<ModalSimulator>(params, request.point, revision);
    built->steady = built->sim->MakeState();
    built->sim->Snapshot(built->steady);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    if (parameters && took > parameter_build_limit_) {
      built->sim.reset();
      std::fprintf(stderr,
                   "aar_node: parameters refused: the build took %.3f s, longer than its bound "
                   "of %.3f s\n",
                   took.count(), parameter_build_limit_.count());
      return built;
    }
    config_ = std::move(config);
    params_ = std::move(params);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aar_node: new linearisation refused: %s\n", e.what());
    built->sim.reset();
  }
  return built;
}

void ModalHost::WorkerMain(const std::stop_token& stop) {
  std::uint32_t revision = active_->sim->description().revision;
  while (!stop.stop_requested()) {
    const timespec until = RealtimeIn(kWorkerWaitNs);
    sem_timedwait(&work_posted_, &until);
    Built* old = nullptr;
    while (retired_.TryPop(old)) delete old;
    Request request;
    if (!requests_.TryPop(request)) continue;
    std::unique_ptr<Built> built = Build(request, revision + 1);
    if (built->sim != nullptr) {
      ++revision;
      if (publisher_) publisher_(built->sim->description());
    }
    Built* handed = built.release();
    if (!ready_.TryPush(handed)) {
      delete handed;  // cannot happen: one request at a time
      continue;
    }
    sem_post(&ready_posted_);
  }
}

}  // namespace aar::node
