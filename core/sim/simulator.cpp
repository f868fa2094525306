#include "core/sim/simulator.hpp"

#include <stdexcept>

#include "core/sim/modal_simulator.hpp"
#include "core/sim/reference_simulator.hpp"
#include "core/sim/relinearising_simulator.hpp"

namespace aar {

const char* SimStatusName(SimStatus status) noexcept {
  switch (status) {
    case SimStatus::kOk:
      return "ok";
    case SimStatus::kNonFinite:
      return "non_finite";
    case SimStatus::kOutOfRange:
      return "out_of_range";
    case SimStatus::kSolverFailure:
      return "solver_failure";
    case SimStatus::kBadInput:
      return "bad_input";
  }
  return "unknown";
}

std::unique_ptr<HoseSimulator> MakeHoseSimulator(const HoseSimParams& params, HoseModelKind kind) {
  switch (kind) {
    case HoseModelKind::kModal:
      if (params.relinearisation.enabled) return std::make_unique<RelinearisingSimulator>(params);
      return std::make_unique<ModalSimulator>(params);
    case HoseModelKind::kReference:
      return std::make_unique<ReferenceSimulator>(params);
  }
  throw std::invalid_argument("unknown hose model kind");
}

}  // namespace aar
