#include "core/config/docking_config.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/test_config.hpp"

namespace aar {
namespace {

/// The restitution relation is solved by bisection to round-off on O(1) values.
constexpr double kRestitutionTol = 1e-12;

TEST(DockingConfig, DefaultFileGivesUsableParams) {
  const Config c = test::TestConfig();
  const DockingParams p = DockingParamsFromConfig(c);
  EXPECT_STREQ(CheckDockingParams(p), "");
  EXPECT_EQ(p.contact.basket.rim_radius, c.docking.basket.rim_radius_m);
  EXPECT_EQ(p.contact.basket.capture_radius, c.docking.basket.capture_radius_m);
  EXPECT_EQ(p.latch.disconnect_force, c.docking.latch.disconnect_force_N);
  EXPECT_EQ(p.approach_radius, c.docking.approach_radius_m);
  // the damping reproduces the configured restitution at its speed
  EXPECT_NEAR(HuntCrossleyRestitution(p.contact.damping, c.docking.contact.restitution_speed_mps),
              c.docking.contact.restitution, kRestitutionTol);
  const ProbeGeometry& probe = p.contact.probe_types[0];
  EXPECT_NEAR(probe.axis_R.norm(), 1.0, 1e-15);
  EXPECT_GT(probe.axis_R.x(), 0.99);
  EXPECT_EQ(probe.tip_R, Vec3(5.6, -0.7, -0.9));
}

TEST(DockingConfig, EachOtherReceiverTypeIsAProbeTypeOfItsReceivers) {
  const Config c = test::TestConfig(
      {"node.receiver_ids=[2, 3, 4, 6]",
       "receiver.other_types=[{ids: [4]}, {ids: [6, 3], probe_tip_m: [7.2, 0.9, -1.1], "
       "probe_axis: [2, 0, 0], probe_shaft_length_m: 1.2}]"});
  const DockingParams p = DockingParamsFromConfig(c);
  EXPECT_STREQ(CheckDockingParams(p), "");
  ASSERT_EQ(p.contact.probe_type_count, 3);
  EXPECT_EQ(ProbeTypeOf(p, 2), 0);
  EXPECT_EQ(ProbeTypeOf(p, 4), 1);
  EXPECT_EQ(ProbeTypeOf(p, 6), 2);
  EXPECT_EQ(ProbeTypeOf(p, 3), 2);
  // type 1 left every probe key out: the defaults; type 2 its own, the axis normalised
  EXPECT_EQ(p.contact.probe_types[1].tip_R, Vec3(5.6, -0.7, -0.9));
  const ProbeGeometry& g = p.contact.probe_types[2];
  EXPECT_EQ(g.tip_R, Vec3(7.2, 0.9, -1.1));
  EXPECT_EQ(g.axis_R, Vec3::UnitX());
  EXPECT_EQ(g.shaft_length, 1.2);
  EXPECT_EQ(g.tip_radius, c.receiver.probe_tip_radius_m);
}

TEST(DockingConfig, ReelTravelsFromFullTrailInwards) {
  const Config c = test::TestConfig({"hose.length_m=25", "docking.reel.travel_m=4"});
  const HoseReelParams r = HoseReelParamsFromConfig(c);
  EXPECT_STREQ(CheckHoseReelParams(r), "");
  EXPECT_EQ(r.max_length, 25.0);
  EXPECT_EQ(r.min_length, 21.0);
  EXPECT_EQ(r.set_tension, c.docking.reel.set_tension_N);
}

TEST(DockingConfig, UndampedRestitutionGivesNoDamping) {
  const Config c = test::TestConfig({"docking.contact.restitution=1"});
  EXPECT_EQ(DockingParamsFromConfig(c).contact.damping, 0.0);
}

}  // namespace
}  // namespace aar
