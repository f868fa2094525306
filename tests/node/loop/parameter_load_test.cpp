#include "node/loop/parameter_load.hpp"

#include <string>

#include <gtest/gtest.h>

#include "tests/support/alloc_counter.hpp"

namespace aar::node {
namespace {

std::string Source(const std::string& relative) {
  return std::string(AAR_SOURCE_DIR) + "/" + relative;
}

const char* Parse(const std::string& text, ParameterSet& set) {
  return ParseParameterText(text.c_str(), text.size() + 1, set);
}

TEST(ParameterText, ParsesDottedPairsOfTheInFlightList) {
  ParameterSet set;
  const std::string text = " hose.normal_drag_coefficient = 1.1 ; drogue.drag_coefficient=0.9;";
  EXPECT_EQ(Parse(text, set), nullptr);  // the pairs view `text`
  ASSERT_EQ(set.count, 2u);
  EXPECT_EQ(set.pairs[0].key, "hose.normal_drag_coefficient");
  EXPECT_EQ(set.pairs[0].value, "1.1");
  EXPECT_EQ(set.pairs[1].key, "drogue.drag_coefficient");
  EXPECT_EQ(set.pairs[1].value, "0.9");
  EXPECT_EQ(Parse("flow.tanker_wake.enabled=false", set), nullptr);
}

TEST(ParameterText, RefusesMappingsPathsAndEverythingOffTheList) {
  ParameterSet set;
  for (const char* bad : {
           "node={rate_hz: 10, publish_rate_hz: 10}",            // the mapping form
           "hose={linear_density_kg_per_m: 1}",                  //
           "flow={tanker_wake: {enabled: false}}",               //
           "receiver.flow_table=/dev/zero",                      // a path
           "node.qos_profile=/tmp/evil.xml",                     //
           "hose.integrator.implicit_table=ARKODE_SDIRK_2_1_2",  // off the list
           "node.rate_hz=10",                                    //
           "hose.length_m=20",                                   // the reel's
           "hose.modes.axial=32",                                // sizes the model
           "flow.turbulence.enabled=true",                       // state sized at start-up
           "hose.axial_stiffness_N=1e308",         // not physics that changes in flight
           "hose.normal_drag_coefficient=[1, 2]",  // not a plain value
           "hose.normal_drag_coefficient=1;hose.normal_drag_coefficient=2",  // twice
           "hose.normal_drag_coefficient",                                   // no '='
           "=1",                                                             // no key
           "hose.normal_drag_coefficient=",                                  // no value
           ";;",                                                             // nothing
           "",                                                               //
       }) {
    EXPECT_NE(Parse(bad, set), nullptr) << bad;
  }
  const char unterminated[4] = {'a', '=', '1', 'x'};
  EXPECT_NE(ParseParameterText(unterminated, sizeof unterminated, set), nullptr);
  EXPECT_NE(ParseParameterText(nullptr, 0, set), nullptr);
}

TEST(ParameterText, ParsingAllocatesNothing) {
  ParameterSet set;
  const char text[] = "hose.normal_drag_coefficient=1.1;tanker.mass_kg=60000;node={x: 1}";
  const test::AllocationCounter allocations;
  EXPECT_NE(ParseParameterText(text, sizeof text, set), nullptr);
  EXPECT_EQ(allocations.count(), 0u);
}

TEST(ParameterText, EveryListedKeyIsAScalarOfTheSchema) {
  const Config config = LoadConfig(Source("config/c130_gripen.yaml"));
  for (const std::string_view key : InFlightParameterKeys()) {
    Config c = config;
    // a value of the wrong type is refused by the schema for that key, not as unknown
    try {
      SetConfigValue(c, std::string(key), "x", "test");
      ADD_FAILURE() << key;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).find("no such key"), std::string::npos) << e.what();
    }
  }
}

TEST(ApplyParameterText, SetsTheConfigDirectlyWithTheSchemasRulesAndUnits) {
  const Config config = LoadConfig(Source("config/c130_gripen.yaml"));
  const Config c =
      ApplyParameterText(config, "hose.normal_drag_coefficient=1.25;flow.slipstream.enabled=false");
  EXPECT_EQ(c.hose.normal_drag_coefficient, 1.25);
  EXPECT_FALSE(c.flow.slipstream.enabled);
  EXPECT_EQ(c.hose.length_m, config.hose.length_m);
  EXPECT_EQ(c.receiver.flow_table, config.receiver.flow_table);
  for (const char* bad :
       {"hose.normal_drag_coefficient=-3", "hose.normal_drag_coefficient=nan",
        "hose.normal_drag_coefficient=1e999", "flow.slipstream.enabled=yes", "node.rate_hz=50"}) {
    try {
      (void)ApplyParameterText(config, bad);
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("SimControl parameters"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aar::node
