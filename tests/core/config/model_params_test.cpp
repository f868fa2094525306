#include "core/config/model_params.hpp"

#include <array>
#include <string>

#include <gtest/gtest.h>

#include "core/atmosphere/isa.hpp"
#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

Vec3 HoseExit(const Config& c) {
  return {c.tanker.hose_exit_m[0], c.tanker.hose_exit_m[1], c.tanker.hose_exit_m[2]};
}

TEST(ModelParams, FlowSwitchesReachTheParameters) {
  const Config c =
      test::TestConfig({"flow.tanker_wake.enabled=false", "flow.slipstream.enabled=false",
                        "flow.receiver_bow_wave.enabled=false"});
  const FlowFieldParams p = FlowFieldParamsFromConfig(c);
  EXPECT_FALSE(p.tanker_wake_enabled);
  EXPECT_FALSE(p.slipstream_enabled);
  EXPECT_FALSE(p.bow_wave_enabled);
  EXPECT_EQ(p.receiver_table, nullptr);
  // the default: wake and slipstream on, bow wave and turbulence off
  const Config d = test::TestConfig();
  const FlowFieldParams q = FlowFieldParamsFromConfig(d);
  EXPECT_TRUE(q.slipstream_enabled);
  EXPECT_FALSE(q.bow_wave_enabled);
  EXPECT_EQ(q.receiver_table, nullptr);
  EXPECT_FALSE(q.turbulence_enabled);
  EXPECT_EQ(q.turbulence_reference_T, HoseExit(d));
  EXPECT_EQ(q.turbulence.params().airspeed, d.flight.true_airspeed_mps);
  EXPECT_GT(q.turbulence.params().scales.sigma.minCoeff(), 0.0);  // light, at 3048 m
  // the switch loads the shipped table, shared by copies of the parameters
  const FlowFieldParams b =
      FlowFieldParamsFromConfig(test::TestConfig({"flow.receiver_bow_wave.enabled=true"}));
  EXPECT_TRUE(b.bow_wave_enabled);
  ASSERT_NE(b.receiver_table, nullptr);
  EXPECT_EQ(b.receiver_table->data().points, (std::array<int, 3>{17, 17, 11}));
  const FlowFieldParams copy = b;
  EXPECT_EQ(copy.receiver_table.get(), b.receiver_table.get());
  EXPECT_TRUE(FlowFieldParamsFromConfig(test::TestConfig({"flow.turbulence.enabled=true"}))
                  .turbulence_enabled);
}

TEST(ModelParams, TheIntegratorMethodAndItsCountsReachTheParameters) {
  const HoseSimParams p =
      test::TestSimParams({"hose.integrator.method=held", "hose.integrator.remainder_points=20",
                           "hose.integrator.mean_field_stations=7"});
  EXPECT_EQ(p.integrator.method, ModalIntegratorMethod::kHeld);
  EXPECT_EQ(p.integrator.remainder_points, 20);
  EXPECT_EQ(p.integrator.mean_field_stations, 7);
  EXPECT_EQ(test::TestSimParams({"hose.integrator.method=stages"}).integrator.method,
            ModalIntegratorMethod::kStages);
  EXPECT_EQ(test::TestSimParams().integrator.method, ModalIntegratorMethod::kHeld);
  EXPECT_EQ(test::TestSimParams({"hose.integrator.method=arkode"}).integrator.method,
            ModalIntegratorMethod::kArkode);
}

TEST(ModelParams, AnUnreadableTableIsAnInputError) {
  const Config c = test::TestConfig(
      {"flow.receiver_bow_wave.enabled=true", "receiver.flow_table=/nonexistent/table.txt"});
  try {
    (void)FlowFieldParamsFromConfig(c);
    ADD_FAILURE() << "accepted a missing table";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/table.txt"), std::string::npos) << e.what();
  }
}

TEST(ModelParams, TheDrydenGeneratorUsesTheFlightConditionAndTheSeed) {
  Config c;
  c.flow.turbulence.severity = TurbulenceSeverity::kSevere;
  c.flow.turbulence.seed = 99;
  const DrydenParams p = DrydenParamsFromConfig(c);
  EXPECT_EQ(p.seed, 99u);
  EXPECT_EQ(p.dt, 1.0 / c.node.rate_hz);
  EXPECT_EQ(p.airspeed, c.flight.true_airspeed_mps);
  EXPECT_EQ(p.scales.sigma, DrydenScalesAt(TurbulenceSeverity::kSevere, c.flight.altitude_m).sigma);
  EXPECT_GE(p.max_distance_m, c.hose.length_m);
}

TEST(ModelParams, SteadyStateParamsComeFromTheConfiguration) {
  const Config c = test::TestConfig({"flight.sideslip_deg=3", "flight.altitude_m=6000"});
  const SteadyStateParams p = SteadyStateParamsFromConfig(c);
  const AirProperties air = Isa({}, 6000.0);
  EXPECT_EQ(p.air.density, air.density);
  EXPECT_EQ(p.air.viscosity, air.viscosity);
  EXPECT_EQ(p.sideslip, c.flight.sideslip_rad);
  EXPECT_EQ(p.airspeed, c.flight.true_airspeed_mps);
  EXPECT_EQ(p.length, c.hose.length_m);
  EXPECT_EQ(p.hose_aero.c_fn, c.hose.normal_drag_coefficient);
  EXPECT_EQ(p.drogue.cg_offset, c.drogue.cg_offset_m);
  EXPECT_EQ(CheckSteadyStateParams(p), "");
}

}  // namespace
}  // namespace aar
