#include "core/config/config.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/units.hpp"
#include "core/config/input_file.hpp"

namespace aar {
namespace {

const std::string kDefaultConfig = std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml";

/// Expects LoadConfigFromString to throw a ConfigError whose message contains every fragment.
void ExpectRejected(const std::string& yaml, const std::vector<std::string>& fragments,
                    const std::vector<std::string>& overrides = {}) {
  try {
    LoadConfigFromString(yaml, "test.yaml", overrides);
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    for (const auto& f : fragments) {
      EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' not in: " << message;
    }
  }
}

TEST(Config, DefaultFileLoadsWithThePapersCoefficients) {
  const Config c = LoadConfig(kDefaultConfig);
  EXPECT_EQ(c.hose.length_m, 30.0);
  EXPECT_EQ(c.hose.tangential_friction_coefficient, 0.0045);
  EXPECT_EQ(c.hose.normal_drag_coefficient, 1.0);
  EXPECT_EQ(c.drogue.drag_coefficient, 0.556);
  EXPECT_EQ(c.drogue.lift_curve_slope_per_rad, 0.382);
  EXPECT_EQ(c.drogue.moment_curve_slope_per_rad, -0.174);
  EXPECT_EQ(c.tanker.propellers.size(), 4u);
}

TEST(Config, EmptyDocumentGivesTheBuiltInDefaults) {
  const Config c = LoadConfigFromString("", "empty.yaml");
  EXPECT_EQ(c.hose.length_m, HoseConfig{}.length_m);
  EXPECT_EQ(c.node.rate_hz, NodeConfig{}.rate_hz);
}

TEST(Config, SetOverridesAKeyAfterLoading) {
  const Config c = LoadConfig(kDefaultConfig, {"hose.length_m=25", "flow.turbulence.enabled=true",
                                               "tanker.hose_exit_m=[1, 2, 3]"});
  EXPECT_EQ(c.hose.length_m, 25.0);
  EXPECT_TRUE(c.flow.turbulence.enabled);
  EXPECT_EQ(c.tanker.hose_exit_m[2], 3.0);
}

TEST(Config, SetCreatesAMissingSection) {
  const Config c = LoadConfigFromString("", "empty.yaml", {"hose.modes.lateral=20"});
  EXPECT_EQ(c.hose.lateral_modes, 20);
}

TEST(Config, NonSiInputIsConvertedOnLoad) {
  const Config c = LoadConfigFromString("flight: {sideslip_deg: 10}", "t.yaml");
  constexpr double kTol = 1e-15;  // one rounding of the deg -> rad product
  EXPECT_NEAR(c.flight.sideslip_rad, 10.0 * kDegToRad, kTol);
}

TEST(Config, ZeroAerodynamicCoefficientsAreValid) {
  const Config c = LoadConfigFromString(
      "hose: {tangential_friction_coefficient: 0, normal_drag_coefficient: 0}\n"
      "drogue: {drag_coefficient: 0, lift_curve_slope_per_rad: 0}",
      "t.yaml");
  EXPECT_EQ(c.hose.normal_drag_coefficient, 0.0);
  EXPECT_EQ(c.drogue.drag_coefficient, 0.0);
}

TEST(Config, RelativePathsResolveAgainstTheFile) {
  const Config c = LoadConfigFromString("receiver: {flow_table: tables/x.aarflow}", "dir/c.yaml");
  EXPECT_EQ(c.receiver.flow_table, "dir/tables/x.aarflow");
}

TEST(Config, ResolvedYamlLoadsBackToTheSameValues) {
  const Config a = LoadConfig(kDefaultConfig);
  const Config b = LoadConfigFromString(ConfigToYaml(a), "dump.yaml");
  EXPECT_EQ(ConfigToYaml(a), ConfigToYaml(b));
  EXPECT_EQ(b.flight.sideslip_rad, a.flight.sideslip_rad);
}

// --- one test per rejection rule -----------------------------------------------------------

TEST(ConfigRejects, BadYamlSyntax) { ExpectRejected("hose: [1, 2", {"test.yaml", "YAML syntax"}); }

TEST(ConfigRejects, TopLevelNotAMapping) { ExpectRejected("- 1\n- 2", {"test.yaml", "mapping"}); }

TEST(ConfigRejects, SectionNotAMapping) {
  ExpectRejected("hose: 3", {"test.yaml:1", "hose", "expected a mapping"});
}

TEST(ConfigRejects, UnknownTopLevelKey) {
  ExpectRejected("hoes: {length_m: 3}", {"test.yaml:1", "unknown key 'hoes'"});
}

TEST(ConfigRejects, UnknownNestedKey) {
  ExpectRejected("hose:\n  lenght_m: 3", {"test.yaml:2", "unknown key 'hose.lenght_m'"});
}

TEST(ConfigRejects, BasketWithoutARestoringMoment) {
  ExpectRejected("drogue:\n  moment_curve_slope_per_rad: 0.0",
                 {"test.yaml:2", "drogue.moment_curve_slope_per_rad = 0 1/rad", "must be < 0",
                  "restoring moment"});
  ExpectRejected("", {"--set", "drogue.moment_curve_slope_per_rad = 0.1 1/rad"},
                 {"drogue.moment_curve_slope_per_rad=0.1"});
}

TEST(ConfigRejects, WrongType) {
  ExpectRejected("hose: {length_m: long}",
                 {"test.yaml:1", "hose.length_m", "expected a number in m", "'long'"});
}

TEST(ConfigRejects, NegativeLength) {
  ExpectRejected("hose:\n  length_m: -3",
                 {"test.yaml:2", "hose.length_m = -3 m", "must be in (0, 200] m"});
}

TEST(ConfigRejects, RelinearisationThresholds) {
  ExpectRejected("hose:\n  relinearisation: {airspeed_change_mps: 0}",
                 {"test.yaml:2", "hose.relinearisation.airspeed_change_mps = 0 m/s"});
  ExpectRejected("hose: {relinearisation: {gravity_direction_change_deg: 120}}",
                 {"hose.relinearisation.gravity_direction_change_deg = 120 deg"});
  ExpectRejected("hose: {relinearisation: {load_factor_change: 0}}",
                 {"hose.relinearisation.load_factor_change = 0"});
  ExpectRejected("hose: {relinearisation: {density_change: -0.1}}",
                 {"hose.relinearisation.density_change = -0.1"});
  ExpectRejected("hose: {relinearisation: {filter_time_s: -1}}",
                 {"hose.relinearisation.filter_time_s = -1 s"});
  ExpectRejected("hose: {relinearisation: {min_interval_s: .nan}}",
                 {"hose.relinearisation.min_interval_s = .nan s", "must be finite"});
  ExpectRejected("hose: {relinearisation: {filter_mode_periods: -0.5}}",
                 {"hose.relinearisation.filter_mode_periods = -0.5 (periods)"});
  ExpectRejected("hose: {relinearisation: {release_fraction: 1}}",
                 {"hose.relinearisation.release_fraction = 1 (fraction)"});
  ExpectRejected("hose: {relinearisation: {hold_s: 1e9}}", {"hose.relinearisation.hold_s = "});
  ExpectRejected("hose: {relinearisation: {blend_s: 11}}",
                 {"hose.relinearisation.blend_s = 11 s", "must be in [0, 10] s"});
  ExpectRejected("hose: {relinearisation: {blend_s: -0.1}}",
                 {"hose.relinearisation.blend_s = -0.1 s"});
  ExpectRejected("hose: {slack_tension_fraction: 1.5}",
                 {"hose.slack_tension_fraction = 1.5 (fraction)"});
  ExpectRejected("hose: {relinearisation: {enabled: sometimes}}", {"hose.relinearisation.enabled"});
}

TEST(Config, RelinearisationKeysLoad) {
  const Config c = LoadConfigFromString(
      "hose: {relinearisation: {enabled: false, gravity_direction_change_deg: 4.5}}", "test.yaml");
  EXPECT_FALSE(c.hose.relinearisation.enabled);
  EXPECT_NEAR(c.hose.relinearisation.gravity_direction_change_rad, 4.5 * kDegToRad,
              4.0 * std::numeric_limits<double>::epsilon());
}

TEST(ConfigRejects, NotANumber) {
  ExpectRejected("hose: {length_m: .nan}", {"hose.length_m = .nan m", "must be finite"});
}

TEST(ConfigRejects, Infinity) {
  ExpectRejected("drogue: {mass_kg: .inf}", {"drogue.mass_kg = .inf kg", "must be finite"});
}

TEST(ConfigRejects, InnerDiameterNotBelowOuter) {
  ExpectRejected("hose: {outer_diameter_m: 0.05, inner_diameter_m: 0.06}",
                 {"test.yaml:1", "hose.inner_diameter_m = 0.06 m",
                  "must be < hose.outer_diameter_m = 0.05 m"});
}

TEST(ConfigRejects, DiameterNotBelowLength) {
  ExpectRejected("hose: {length_m: 0.05, outer_diameter_m: 0.06, inner_diameter_m: 0.01}",
                 {"hose.outer_diameter_m = 0.06 m", "must be < hose.length_m = 0.05 m"});
}

TEST(ConfigRejects, NegativeStiffness) {
  ExpectRejected("hose: {axial_stiffness_N: -1}", {"hose.axial_stiffness_N = -1 N", "> 0 N"});
}

TEST(ConfigRejects, NegativeDragCoefficient) {
  ExpectRejected("hose: {normal_drag_coefficient: -0.1}",
                 {"hose.normal_drag_coefficient = -0.1", "must be in [0, 5]"});
}

TEST(ConfigRejects, AirspeedOutOfRange) {
  ExpectRejected("flight: {true_airspeed_mps: 500}",
                 {"flight.true_airspeed_mps = 500 m/s", "must be in [20, 340] m/s"});
}

TEST(ConfigRejects, TooManyModes) {
  ExpectRejected("hose: {modes: {lateral: 33}}",
                 {"hose.modes.lateral = 33", "must be an integer in [1, 32]"});
}

TEST(ConfigRejects, ModesNotAnInteger) {
  ExpectRejected("hose: {modes: {axial: 2.5}}", {"hose.modes.axial", "expected an integer"});
}

TEST(ConfigRejects, UnknownEnumWord) {
  ExpectRejected("hose: {root_condition: welded}",
                 {"hose.root_condition = 'welded'", "must be one of clamped|pinned"});
}

TEST(ConfigRejects, TankerWakeKeys) {
  ExpectRejected("flow: {tanker_wake: {lift_coefficient: -0.1}}",
                 {"flow.tanker_wake.lift_coefficient = -0.1 (C_L)", "must be in [0, 4]"});
  ExpectRejected("flow: {tanker_wake: {eddy_viscosity_ratio: 0.5}}",
                 {"flow.tanker_wake.eddy_viscosity_ratio = 0.5", "must be in [0, 0.01]"});
  ExpectRejected("flow: {tanker_wake: {descent: sideways}}",
                 {"flow.tanker_wake.descent = 'sideways'", "mutual_induction|fixed"});
  ExpectRejected("flow: {tanker_wake: {descent_rate_mps: 25}}",
                 {"flow.tanker_wake.descent_rate_mps = 25 m/s", "must be in [-20, 20] m/s"});
  ExpectRejected("flow: {tanker_wake: {origin_x_m: .inf}}",
                 {"flow.tanker_wake.origin_x_m", "must be finite"});
  ExpectRejected("flow: {tanker_wake: {origin_z_m: -150}}",
                 {"flow.tanker_wake.origin_z_m = -150 m", "must be in [-100, 100] m"});
}

TEST(Config, TankerWakeKeysLoad) {
  const Config c = LoadConfigFromString(
      "flow: {tanker_wake: {lift_coefficient: 0.7, descent: fixed, descent_rate_mps: -0.5}}",
      "test.yaml");
  EXPECT_EQ(c.flow.tanker_wake.lift_coefficient, 0.7);
  EXPECT_EQ(c.flow.tanker_wake.descent, VortexDescentModel::kFixed);
  EXPECT_EQ(c.flow.tanker_wake.descent_rate_mps, -0.5);
}

TEST(ConfigRejects, BadBoolean) {
  ExpectRejected("flow: {turbulence: {enabled: sometimes}}",
                 {"flow.turbulence.enabled", "expected true or false"});
}

TEST(ConfigRejects, VectorOfWrongLength) {
  ExpectRejected("tanker: {hose_exit_m: [1, 2]}",
                 {"tanker.hose_exit_m", "expected a list of 3 numbers in m"});
}

TEST(ConfigRejects, VectorElementNotFinite) {
  ExpectRejected("drogue: {inertia_kg_m2: [1, .nan, 1]}",
                 {"drogue.inertia_kg_m2[1] = .nan", "must be finite"});
}

TEST(ConfigRejects, VectorElementOutOfRange) {
  ExpectRejected("drogue: {inertia_kg_m2: [1, 0, 1]}",
                 {"drogue.inertia_kg_m2[1] = 0 kg m^2", "must be > 0 kg m^2"});
}

TEST(ConfigRejects, TooManyPropellers) {
  std::string yaml = "tanker:\n  propellers:\n";
  for (int i = 0; i < 9; ++i) yaml += "    - {}\n";
  ExpectRejected(yaml, {"tanker.propellers has 9 entries", "at most 8"});
}

TEST(ConfigRejects, UnknownKeyInPropeller) {
  ExpectRejected("tanker: {propellers: [{blades: 4}]}",
                 {"unknown key 'tanker.propellers[0].blades'"});
}

TEST(ConfigRejects, HubLargerThanDisk) {
  ExpectRejected("tanker: {propellers: [{diameter_m: 1.0, hub_radius_m: 0.6}]}",
                 {"tanker.propellers[0].hub_radius_m = 0.6 m", "must be < half the diameter"});
}

TEST(ConfigRejects, PropellerWithoutThrustOrPower) {
  ExpectRejected("tanker: {propellers: [{shaft_power_W: 0, thrust_N: 0}]}",
                 {"propeller 0 has neither thrust_N nor shaft_power_W"});
}

TEST(ConfigRejects, TooFewReferenceSegments) {
  ExpectRejected("reference: {segments: 2}", {"reference.segments"});
}

TEST(ConfigRejects, NegativeInternalDamping) {
  ExpectRejected("reference: {internal_damping_s: -1}", {"reference.internal_damping_s"});
}

TEST(ConfigRejects, PublishRateNotADivisor) {
  ExpectRejected("node: {rate_hz: 100, publish_rate_hz: 30}",
                 {"node.publish_rate_hz = 30 Hz", "must divide node.rate_hz = 100 Hz"});
}

TEST(ConfigRejects, FreezeBeforeTimeout) {
  ExpectRejected("node: {input_timeout_s: 1.0, freeze_after_s: 0.5}",
                 {"node.freeze_after_s = 0.5 s", "must be >= node.input_timeout_s = 1 s"});
}

TEST(ConfigRejects, BowWaveWithoutTable) {
  ExpectRejected("flow: {receiver_bow_wave: {enabled: true}}",
                 {"flow.receiver_bow_wave.enabled is true but receiver.flow_table is empty"});
}

TEST(ConfigRejects, PriorityOutOfRange) {
  ExpectRejected("node: {realtime: {priority: 120}}", {"node.realtime.priority = 120"});
  ExpectRejected("node: {reel_speed_mps: 0}", {"node.reel_speed_mps = 0 m/s"});
  ExpectRejected("node: {reel_step_m: -0.1}", {"node.reel_step_m = -0.1 m"});
}

TEST(ConfigRejects, ReceiverIdsNotIntegers) {
  ExpectRejected("node: {receiver_ids: [2, x]}", {"node.receiver_ids[1]: expected an integer"});
}

TEST(ConfigRejects, TooManyReceivers) {
  ExpectRejected("node: {receiver_ids: [2, 3, 4, 5, 6, 7, 8, 9, 10]}",
                 {"node.receiver_ids has 9 entries: at most 8"});
}

TEST(ConfigRejects, ReceiverIdEqualsTankerId) {
  ExpectRejected("node: {tanker_id: 5, receiver_ids: [2, 5]}",
                 {"node.receiver_ids[1] = 5", "must differ from node.tanker_id"});
}

TEST(ConfigRejects, ReceiverIdTwice) {
  ExpectRejected("node: {receiver_ids: [3, 3]}", {"node.receiver_ids[1] = 3", "appears twice"});
}

TEST(ConfigRejects, SecurityWithoutAFolder) {
  ExpectRejected("node: {security: {enabled: true}}",
                 {"node.security.directory is empty", "node.security.enabled is true"});
}

TEST(ConfigRejects, SecurityIdentityThatIsNotAPlainWord) {
  // an identity names files in the folder: no path, no upper case, nothing empty-looking
  for (const char* bad : {"../node", "Node", "1node", "a/b", "x y"}) {
    ExpectRejected("node: {security: {identity: '" + std::string(bad) + "'}}",
                   {"node.security.identity = '" + std::string(bad) + "'", "a-z, 0-9 and _"});
  }
}

TEST(ConfigRejects, SecurityEnabledIsNotABoolean) {
  ExpectRejected("node: {security: {enabled: maybe}}",
                 {"node.security.enabled", "expected true or false"});
}

TEST(Config, SecurityKeysLoadAndTheFolderResolvesAgainstTheFile) {
  const Config c = LoadConfigFromString(
      "node: {security: {enabled: true, directory: sec, identity: ig2}}", "dir/c.yaml");
  EXPECT_TRUE(c.node.security.enabled);
  EXPECT_EQ(c.node.security.directory, "dir/sec");
  EXPECT_EQ(c.node.security.identity, "ig2");
  EXPECT_FALSE(Config().node.security.enabled) << "plain DDS unless asked for";
}

TEST(ConfigRejects, IntegratorMethodAndHeldStepCounts) {
  ExpectRejected("hose: {integrator: {method: euler}}",
                 {"hose.integrator.method", "euler", "arkode"});
  ExpectRejected("hose: {integrator: {remainder_points: 5}}",
                 {"hose.integrator.remainder_points = 5", "must be 0", ">= 8"});
  ExpectRejected("hose: {integrator: {remainder_points: 129}}",
                 {"hose.integrator.remainder_points"});
  ExpectRejected("hose: {integrator: {mean_field_stations: 2}}",
                 {"hose.integrator.mean_field_stations = 2", "must be 0", ">= 3"});
  ExpectRejected("hose: {integrator: {mean_field_stations: 65}}",
                 {"hose.integrator.mean_field_stations"});
}

TEST(Config, IntegratorMethodIsReadWithItsCounts) {
  const Config c = LoadConfigFromString(
      "hose: {integrator: {method: held, remainder_points: 0, mean_field_stations: 9}}", "c.yaml");
  EXPECT_EQ(c.hose.integrator_method, ModalIntegratorMethod::kHeld);
  EXPECT_EQ(c.hose.remainder_points, 0);
  EXPECT_EQ(c.hose.mean_field_stations, 9);
  EXPECT_EQ(LoadConfig(kDefaultConfig).hose.integrator_method, ModalIntegratorMethod::kHeld);
}

TEST(ConfigRejects, MissingFile) {
  try {
    LoadConfig("/nonexistent/aar.yaml");
    ADD_FAILURE() << "accepted a missing file";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/aar.yaml: cannot open"), std::string::npos);
  }
}

/// A file `name` with `text` in a fresh folder of the build tree.
std::string WriteFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(AAR_BINARY_DIR) / "config_test_files";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

/// The ConfigError message LoadConfig gives for `path`, checking that it is one line.
std::string LoadConfigError(const std::string& path) {
  try {
    (void)LoadConfig(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const ConfigError& e) {
    std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    return message;
  }
  return "";
}

TEST(ConfigRejects, AnEmptyFile) {
  const std::string path = WriteFile("empty.yaml", "# nothing but a comment\n");
  EXPECT_EQ(LoadConfigError(path), path + ":1: no keys (the file is empty or only comments)");
}

TEST(ConfigRejects, AKeyGivenTwice) {
  ExpectRejected("hose:\n  length_m: 25\n  length_m: 30\n",
                 {"test.yaml:3: key 'hose.length_m' is given twice (lines 2 and 3)"});
  ExpectRejected("hose: {length_m: 25}\nhose: {length_m: 30}\n",
                 {"test.yaml:2: key 'hose' is given twice (lines 1 and 2)"});
}

TEST(ConfigRejects, AComplexKey) {
  ExpectRejected("hose:\n  ? [a, b]\n  : 1\n", {"test.yaml:2:", "complex keys are not supported"});
}

TEST(ConfigRejects, AFileThatIsNotRegularOrTooLarge) {
  EXPECT_NE(LoadConfigError("/dev/zero").find("/dev/zero: not a regular file but a device"),
            std::string::npos);
  const std::string dir = std::filesystem::path(WriteFile("x.yaml", "a: 1")).parent_path();
  EXPECT_NE(LoadConfigError(dir).find("not a regular file but a directory"), std::string::npos);
  const std::string big = WriteFile("big.yaml", "");
  std::filesystem::resize_file(big, kMaxYamlFileBytes + 1);
  EXPECT_NE(LoadConfigError(big).find("exceeds the limit of 1 MiB"), std::string::npos);
}

TEST(ConfigRejects, SetNamesTheOverrideAsOrigin) {
  ExpectRejected("", {"--set hose.length_m", "hose.length_m = -1 m"}, {"hose.length_m=-1"});
}

TEST(ConfigRejects, SetOfAnUnknownKey) {
  ExpectRejected("", {"--set hose.lenght_m", "unknown key 'hose.lenght_m'"}, {"hose.lenght_m=1"});
}

TEST(ConfigRejects, SetWithoutEquals) {
  ExpectRejected("", {"--set hose.length_m", "expected dotted.key=value"}, {"hose.length_m"});
}

TEST(SetConfigValue, SetsOneScalarByTheSchemasRuleAndUnit) {
  Config c;
  SetConfigValue(c, "hose.normal_drag_coefficient", "1.3", "cmd");
  EXPECT_EQ(c.hose.normal_drag_coefficient, 1.3);
  SetConfigValue(c, "flight.sideslip_deg", "2", "cmd");
  EXPECT_DOUBLE_EQ(c.flight.sideslip_rad, 2.0 * kDegToRad);
  SetConfigValue(c, "flow.tanker_wake.enabled", "false", "cmd");
  EXPECT_FALSE(c.flow.tanker_wake.enabled);
  SetConfigValue(c, "flow.tanker_wake.core_model", "lamb_oseen", "cmd");
  EXPECT_EQ(c.flow.tanker_wake.core_model, VortexCoreModel::kLambOseen);
  SetConfigValue(c, "hose.modes.axial", "4", "cmd");
  EXPECT_EQ(c.hose.axial_modes, 4);
}

TEST(SetConfigValue, RefusesWhatAFileWouldRefuseAndAnythingNotAScalar) {
  const Config original;
  struct Case {
    const char* key;
    const char* value;
    const char* fragment;
  };
  for (const Case& k : std::initializer_list<Case>{
           {"hose.normal_drag_coefficient", "-1", "must be in [0, 5]"},
           {"hose.normal_drag_coefficient", "nan", "must be finite"},
           {"hose.normal_drag_coefficient", "1e999", "expected a number"},
           {"hose.normal_drag_coefficient", "1.0x", "expected a number"},
           {"hose.normal_drag_coefficient", "{a: 1}", "expected a number"},
           {"hose.modes.axial", "2.5", "expected an integer"},
           {"hose.modes.axial", "99", "must be in [1, 32]"},
           {"flow.tanker_wake.enabled", "yes", "true or false"},
           {"flow.tanker_wake.core_model", "x", "must be one of"},
           {"receiver.flow_table", "/dev/zero", "holds a file path"},
           {"node.qos_profile", "/tmp/q.xml", "holds a file path"},
           {"tanker.hose_exit_m", "1", "holds a list"},
           {"hose", "1", "is a mapping"},
           {"node", "{rate_hz: 10}", "is a mapping"},
           {"tanker.propellers", "[]", "list entry"},
           {"tanker.propellers[0].thrust_N", "1", "list entry"},
           {"no.such.key", "1", "no such key"},
           {"hose.inner_diameter_m", "0.4", "must be < hose.outer_diameter_m"},
       }) {
    Config c = original;
    try {
      SetConfigValue(c, k.key, k.value, "SimControl");
      ADD_FAILURE() << k.key << "=" << k.value;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(k.fragment), std::string::npos) << what;
      EXPECT_NE(what.find(k.key), std::string::npos) << what;
    }
    EXPECT_EQ(ConfigToYaml(c), ConfigToYaml(original)) << "changed by a refused " << k.key;
  }
}

TEST(ConfigRejects, ProbeKeysOutOfRange) {
  ExpectRejected("receiver: {probe_tip_radius_m: 0}",
                 {"test.yaml:1", "receiver.probe_tip_radius_m = 0 m", "must be in (0, 0.5] m"});
  ExpectRejected("receiver: {probe_shaft_radius_m: -0.1}",
                 {"receiver.probe_shaft_radius_m = -0.1 m", "must be in (0, 0.5] m"});
  ExpectRejected("receiver: {probe_shaft_length_m: 30}",
                 {"receiver.probe_shaft_length_m = 30 m", "must be in [0, 20] m"});
  ExpectRejected("receiver: {probe_axis: [1, 2]}",
                 {"receiver.probe_axis: expected a list of 3 numbers"});
}

TEST(ConfigRejects, ProbeAxisZero) {
  ExpectRejected("receiver: {probe_axis: [0, 0, 0]}",
                 {"receiver.probe_axis = [0, 0, 0]", "must not be the zero vector"});
}

TEST(ConfigRejects, ProbeShaftThickerThanItsTip) {
  ExpectRejected("receiver: {probe_shaft_radius_m: 0.05}",
                 {"receiver.probe_shaft_radius_m = 0.05 m", "<= receiver.probe_tip_radius_m"});
}

TEST(Config, OtherReceiverTypesCarryTheirOwnProbeAndReceivers) {
  const Config c = LoadConfigFromString(
      "node: {receiver_ids: [2, 3, 4]}\n"
      "receiver:\n"
      "  other_types:\n"
      "    - {type: F/A-18C, ids: [3, 4], probe_tip_m: [7.2, 0.9, -1.1], probe_axis: [1, 0, 0]}\n",
      "test.yaml");
  ASSERT_EQ(c.receiver.other_types.size(), 1U);
  const ReceiverTypeConfig& t = c.receiver.other_types[0];
  EXPECT_EQ(t.type, "F/A-18C");
  EXPECT_EQ(t.ids, (std::vector<int>{3, 4}));
  EXPECT_EQ(t.probe_tip_m, (std::array<double, 3>{7.2, 0.9, -1.1}));
  EXPECT_EQ(t.probe_axis, (std::array<double, 3>{1.0, 0.0, 0.0}));
  // a key left out takes its default, as in the receiver section
  EXPECT_EQ(t.probe_tip_radius_m, ProbeConfig{}.probe_tip_radius_m);
  EXPECT_EQ(t.probe_shaft_length_m, ProbeConfig{}.probe_shaft_length_m);
  // the receiver section keeps its own probe
  EXPECT_EQ(c.receiver.probe_tip_m, (std::array<double, 3>{5.6, -0.7, -0.9}));
  // and the dump reads back to the same
  const Config again = LoadConfigFromString(ConfigToYaml(c), "dump.yaml");
  EXPECT_EQ(ConfigToYaml(again), ConfigToYaml(c));
  EXPECT_TRUE(LoadConfig(kDefaultConfig).receiver.other_types.empty());
}

TEST(ConfigRejects, OtherReceiverTypesBadReceiversOrProbes) {
  const std::string tracked = "node: {receiver_ids: [2, 3, 4]}\n";
  ExpectRejected(tracked + "receiver: {other_types: [{ids: [5]}]}",
                 {"receiver.other_types[0].ids[0] = 5", "must be one of node.receiver_ids"});
  ExpectRejected(
      tracked + "receiver: {other_types: [{ids: [3]}, {ids: [4, 3]}]}",
      {"receiver.other_types[1].ids[1] = 3", "already has a type", "receiver.other_types[0]"});
  ExpectRejected(tracked + "receiver: {other_types: [{ids: [3, 3]}]}",
                 {"receiver.other_types[0].ids[1] = 3", "already has a type"});
  ExpectRejected(tracked + "receiver: {other_types: [{ids: []}]}",
                 {"receiver.other_types[0].ids is empty"});
  ExpectRejected(tracked + "receiver: {other_types: [{ids: [3], probe_axis: [0, 0, 0]}]}",
                 {"receiver.other_types[0].probe_axis = [0, 0, 0]", "must not be the zero vector"});
  ExpectRejected(tracked + "receiver: {other_types: [{ids: [3], probe_shaft_radius_m: 0.05}]}",
                 {"receiver.other_types[0].probe_shaft_radius_m = 0.05 m",
                  "<= receiver.other_types[0].probe_tip_radius_m"});
  ExpectRejected(tracked + "receiver: {other_types: [{ids: [3], probe_tip_radius_m: 0.05}]}",
                 {"docking.basket.capture_radius_m",
                  "docking.basket.throat_radius_m - receiver.other_types[0].probe_tip_radius_m"});
  ExpectRejected(tracked + "receiver: {other_types: [{ids: [3], probe_tip_m: [90, 0, 0]}]}",
                 {"receiver.other_types[0].probe_tip_m", "must be in [-50, 50] m"});
  ExpectRejected(tracked + "receiver: {other_types: [{ids: [3], probe_tip_mm: [1, 0, 0]}]}",
                 {"unknown key 'receiver.other_types[0].probe_tip_mm'"});
  // at most seven other types
  std::string eight =
      "node: {receiver_ids: [1, 2, 3, 4, 5, 6, 7, 8], tanker_id: 9}\n"
      "receiver: {other_types: [";
  for (int i = 1; i <= 8; ++i)
    eight += (i > 1 ? ", {ids: [" : "{ids: [") + std::to_string(i) + "]}";
  ExpectRejected(eight + "]}", {"receiver.other_types has 8 entries", "at most 7"});
}

TEST(ConfigRejects, DockingKeysOutOfRange) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"docking: {basket: {rim_radius_m: 0}}", "docking.basket.rim_radius_m = 0 m"},
      {"docking: {basket: {rim_tube_radius_m: 1}}", "docking.basket.rim_tube_radius_m = 1 m"},
      {"docking: {basket: {canopy_depth_m: -1}}", "docking.basket.canopy_depth_m = -1 m"},
      {"docking: {basket: {throat_radius_m: 0}}", "docking.basket.throat_radius_m = 0 m"},
      {"docking: {basket: {throat_depth_m: 0}}", "docking.basket.throat_depth_m = 0 m"},
      {"docking: {basket: {capture_radius_m: -0.01}}", "docking.basket.capture_radius_m = -0.01 m"},
      {"docking: {contact: {rim_stiffness_N_per_m: 0}}",
       "docking.contact.rim_stiffness_N_per_m = 0 N/m"},
      {"docking: {contact: {canopy_stiffness_N_per_m: -5}}",
       "docking.contact.canopy_stiffness_N_per_m = -5 N/m"},
      {"docking: {contact: {coupling_stiffness_N_per_m: 0}}",
       "docking.contact.coupling_stiffness_N_per_m = 0 N/m"},
      {"docking: {contact: {restitution: 0}}", "docking.contact.restitution = 0 (-)"},
      {"docking: {contact: {restitution: 1.5}}", "docking.contact.restitution = 1.5 (-)"},
      {"docking: {contact: {restitution_speed_mps: 0}}",
       "docking.contact.restitution_speed_mps = 0 m/s"},
      {"docking: {contact: {friction_coefficient: -0.1}}",
       "docking.contact.friction_coefficient = -0.1 (mu)"},
      {"docking: {latch: {min_closure_speed_mps: -1}}",
       "docking.latch.min_closure_speed_mps = -1 m/s"},
      {"docking: {latch: {max_closure_speed_mps: 0}}",
       "docking.latch.max_closure_speed_mps = 0 m/s"},
      {"docking: {latch: {disconnect_force_N: 0}}", "docking.latch.disconnect_force_N = 0 N"},
      {"docking: {latch: {breakaway_force_N: -1}}", "docking.latch.breakaway_force_N = -1 N"},
      {"docking: {latch: {breakaway_cone_deg: 90}}", "docking.latch.breakaway_cone_deg = 90 deg"},
      {"docking: {approach_radius_m: 0}", "docking.approach_radius_m = 0 m"},
      {"docking: {reel: {set_tension_N: 0}}", "docking.reel.set_tension_N = 0 N"},
      {"docking: {reel: {response_time_s: 0}}", "docking.reel.response_time_s = 0 s"},
      {"docking: {reel: {design_stiffness_N_per_m: 0}}",
       "docking.reel.design_stiffness_N_per_m = 0 N/m"},
      {"docking: {reel: {max_take_up_rate_mps: 0}}", "docking.reel.max_take_up_rate_mps = 0 m/s"},
      {"docking: {reel: {max_pay_out_rate_mps: 0}}", "docking.reel.max_pay_out_rate_mps = 0 m/s"},
      {"docking: {reel: {travel_m: 0}}", "docking.reel.travel_m = 0 m"},
      {"docking: {reel: {slack_tension_N: -1}}", "docking.reel.slack_tension_N = -1 N"},
      {"docking: {reel: {rearm_tension_N: 0}}", "docking.reel.rearm_tension_N = 0 N"},
  };
  for (const auto& [yaml, fragment] : cases) ExpectRejected(yaml, {"test.yaml:1", fragment});
  ExpectRejected("docking: {basket: {rim_radius_mm: 400}}",
                 {"unknown key 'docking.basket.rim_radius_mm'"});
}

TEST(ConfigRejects, DockingCrossFieldRules) {
  ExpectRejected("docking: {basket: {throat_radius_m: 0.03}}",
                 {"docking.basket.throat_radius_m = 0.03 m", "> receiver.probe_tip_radius_m"});
  ExpectRejected("docking: {basket: {capture_radius_m: 0.03}}",
                 {"docking.basket.capture_radius_m = 0.03 m",
                  "<= docking.basket.throat_radius_m - receiver.probe_tip_radius_m = 0.02 m"});
  ExpectRejected("docking: {basket: {rim_radius_m: 0.07}}",
                 {"docking.basket.rim_radius_m = 0.07 m", "> docking.basket.throat_radius_m"});
  ExpectRejected("docking: {latch: {max_closure_speed_mps: 0.5}}",
                 {"docking.latch.max_closure_speed_mps = 0.5 m/s",
                  "> docking.latch.min_closure_speed_mps = 1 m/s"});
  ExpectRejected(
      "docking: {latch: {breakaway_force_N: 1000}}",
      {"docking.latch.breakaway_force_N = 1000 N", "> docking.latch.disconnect_force_N"});
  ExpectRejected("docking: {approach_radius_m: 0.3}",
                 {"docking.approach_radius_m = 0.3 m", "> docking.basket.rim_radius_m"});
  ExpectRejected("docking: {reel: {travel_m: 40}}",
                 {"docking.reel.travel_m = 40 m", "< hose.length_m = 30 m"});
  ExpectRejected("docking: {reel: {slack_tension_N: 600}}",
                 {"docking.reel.slack_tension_N = 600 N", "< docking.reel.rearm_tension_N"});
  ExpectRejected("docking: {reel: {rearm_tension_N: 2000}}",
                 {"docking.reel.rearm_tension_N = 2000 N", "<= docking.reel.set_tension_N"});
  // the rule names the line of the key it blames
  ExpectRejected("docking:\n  reel:\n    travel_m: 40\n", {"test.yaml:3"});
}

}  // namespace
}  // namespace aar
