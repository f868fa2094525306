#include "node/loop/modal_host.hpp"

namespace aar::node {

ModalHost::ModalHost(const Config& config)
    : sim_(std::make_unique<ModalSimulator>(config)), steady_(sim_->MakeState()) {
  sim_->Snapshot(steady_);
}

ModalHost::~ModalHost() = default;

HoseSimulator& ModalHost::active() noexcept { return *sim_; }

CommandOutcome ModalHost::ResetToSteady() noexcept {
  const SimOutputs& out = sim_->outputs();
  steady_.time_s = out.sim_time_s;
  steady_.frame = out.frame;
  sim_->Restore(steady_);
  return CommandOutcome::kDone;
}

}  // namespace aar::node
