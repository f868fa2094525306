#include "core/config/docking_config.hpp"

#include <cmath>
#include <string>

namespace aar {

static_assert(kMaxDockingProbes == static_cast<int>(kMaxNodeReceivers),
              "every tracked receiver has a probe slot in the contact model");
static_assert(kMaxProbeTypes == static_cast<int>(kMaxOtherReceiverTypes) + 1,
              "the receiver section's probe and each of its other types have a probe type");

namespace {

Vec3 ToVec3(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

}  // namespace

ProbeGeometry ProbeGeometryFromConfig(const ProbeConfig& r) {
  ProbeGeometry p;
  p.tip_R = ToVec3(r.probe_tip_m);
  p.axis_R = ToVec3(r.probe_axis).normalized();
  p.tip_radius = r.probe_tip_radius_m;
  p.shaft_radius = r.probe_shaft_radius_m;
  p.shaft_length = r.probe_shaft_length_m;
  return p;
}

DockingParams DockingParamsFromConfig(const Config& config) {
  const DockingConfig& d = config.docking;
  DockingParams p;
  BasketGeometry& b = p.contact.basket;
  b.rim_radius = d.basket.rim_radius_m;
  b.rim_tube_radius = d.basket.rim_tube_radius_m;
  b.canopy_depth = d.basket.canopy_depth_m;
  b.throat_radius = d.basket.throat_radius_m;
  b.throat_depth = d.basket.throat_depth_m;
  b.capture_radius = d.basket.capture_radius_m;
  // type 0 the receiver section's probe, then each of its other types with its receivers
  p.contact.probe_types[0] = ProbeGeometryFromConfig(config.receiver);
  p.contact.probe_type_count = 1;
  std::size_t typed = 0;
  for (const ReceiverTypeConfig& type : config.receiver.other_types) {
    const int index = p.contact.probe_type_count++;
    p.contact.probe_types[static_cast<std::size_t>(index)] = ProbeGeometryFromConfig(type);
    for (const int id : type.ids) {
      if (typed == p.typed_receiver_ids.size()) break;  // at most node.receiver_ids: validated
      p.typed_receiver_ids[typed] = static_cast<std::uint32_t>(id);
      p.typed_receiver_types[typed] = index;
      ++typed;
    }
  }
  p.contact.rim_stiffness = d.contact.rim_stiffness_N_per_m;
  p.contact.canopy_stiffness = d.contact.canopy_stiffness_N_per_m;
  p.contact.coupling_stiffness = d.contact.coupling_stiffness_N_per_m;
  p.contact.damping =
      d.contact.restitution < 1.0
          ? HuntCrossleyDamping(d.contact.restitution, d.contact.restitution_speed_mps)
          : 0.0;
  p.contact.friction_coefficient = d.contact.friction_coefficient;
  p.latch.min_closure_speed = d.latch.min_closure_speed_mps;
  p.latch.max_closure_speed = d.latch.max_closure_speed_mps;
  p.latch.disconnect_force = d.latch.disconnect_force_N;
  p.latch.breakaway_force = d.latch.breakaway_force_N;
  p.latch.breakaway_cone = d.latch.breakaway_cone_rad;
  p.approach_radius = d.approach_radius_m;
  if (const char* why = CheckDockingParams(p); why[0] != '\0') {
    throw ConfigError(config.source + ": docking: " + why);
  }
  return p;
}

HoseReelParams HoseReelParamsFromConfig(const Config& config) {
  const DockingReelConfig& r = config.docking.reel;
  HoseReelParams p;
  p.set_tension = r.set_tension_N;
  p.response_time = r.response_time_s;
  p.design_stiffness = r.design_stiffness_N_per_m;
  p.max_take_up_rate = r.max_take_up_rate_mps;
  p.max_pay_out_rate = r.max_pay_out_rate_mps;
  p.max_length = config.hose.length_m;
  p.min_length = config.hose.length_m - r.travel_m;
  p.slack_tension = r.slack_tension_N;
  p.rearm_tension = r.rearm_tension_N;
  if (const char* why = CheckHoseReelParams(p); why[0] != '\0') {
    throw ConfigError(config.source + ": docking.reel: " + why);
  }
  return p;
}

}  // namespace aar
