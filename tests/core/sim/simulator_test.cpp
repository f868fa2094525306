#include "core/sim/simulator.hpp"

#include <memory>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/sim/modal_simulator.hpp"
#include "core/sim/reference_simulator.hpp"
#include "core/sim/relinearising_simulator.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

TEST(Simulator, EveryStatusHasItsOwnName) {
  std::set<std::string> names;
  for (SimStatus s : {SimStatus::kOk, SimStatus::kNonFinite, SimStatus::kOutOfRange,
                      SimStatus::kSolverFailure, SimStatus::kBadInput}) {
    const std::string name = SimStatusName(s);
    EXPECT_NE(name, "unknown");
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 5u);
  EXPECT_STREQ(SimStatusName(SimStatus::kOk), "ok");
}

TEST(Simulator, TheFactoryBuildsTheModelAskedForAndReLinearisesOnlyWhenTheRuleIsOn) {
  const HoseSimParams on = test::TestSimParams({"hose.relinearisation.enabled=true"});
  const HoseSimParams off = test::TestSimParams({"hose.relinearisation.enabled=false"});
  const auto relinearising = MakeHoseSimulator(on, HoseModelKind::kModal);
  EXPECT_NE(dynamic_cast<RelinearisingSimulator*>(relinearising.get()), nullptr);
  const auto modal = MakeHoseSimulator(off, HoseModelKind::kModal);
  EXPECT_NE(dynamic_cast<ModalSimulator*>(modal.get()), nullptr);
  EXPECT_NE(dynamic_cast<RealTimeSimulator*>(modal.get()), nullptr);  // the loop may step it
  const auto reference = MakeHoseSimulator(off, HoseModelKind::kReference);
  EXPECT_NE(dynamic_cast<ReferenceSimulator*>(reference.get()), nullptr);
  EXPECT_EQ(dynamic_cast<RealTimeSimulator*>(reference.get()), nullptr);  // adaptive: never
  EXPECT_EQ(modal->dt(), reference->dt());
}

}  // namespace
}  // namespace aar
