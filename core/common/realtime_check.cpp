#include "core/common/realtime_check.hpp"

#include <atomic>

#include <Eigen/Core>

namespace aar {
namespace {

std::atomic<bool> g_checks_enabled{false};

}  // namespace

void EnableRealTimeAllocationChecks() noexcept { g_checks_enabled.store(true); }

bool RealTimeAllocationChecksEnabled() noexcept {
#ifdef EIGEN_RUNTIME_NO_MALLOC
  return g_checks_enabled.load(std::memory_order_relaxed);
#else
  return false;
#endif
}

RealTimeSection::RealTimeSection() noexcept {
#ifdef EIGEN_RUNTIME_NO_MALLOC
  if (RealTimeAllocationChecksEnabled()) {
    armed_ = true;
    previous_ = Eigen::internal::is_malloc_allowed();
    Eigen::internal::set_is_malloc_allowed(false);
  }
#endif
}

RealTimeSection::~RealTimeSection() {
#ifdef EIGEN_RUNTIME_NO_MALLOC
  if (armed_) Eigen::internal::set_is_malloc_allowed(previous_);
#endif
}

}  // namespace aar
