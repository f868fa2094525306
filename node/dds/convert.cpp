#include "node/dds/convert.hpp"

#include <algorithm>
#include <cstddef>

namespace aar::node {
namespace {

// the value an unknown role is carried as: none of aar::AircraftRole's
constexpr std::uint32_t kUnknownRoleValue = 0xffffffffu;

::aar::CommandResult ToIdl(CommandResult r) noexcept {
  switch (r) {
    case CommandResult::kNone:
      return ::aar::COMMAND_NONE;
    case CommandResult::kPending:
      return ::aar::COMMAND_PENDING;
    case CommandResult::kAccepted:
      return ::aar::COMMAND_ACCEPTED;
    case CommandResult::kRejected:
      return ::aar::COMMAND_REJECTED;
  }
  return ::aar::COMMAND_REJECTED;
}

CommandResult FromIdl(::aar::CommandResult r) noexcept {
  switch (r) {
    case ::aar::COMMAND_NONE:
      return CommandResult::kNone;
    case ::aar::COMMAND_PENDING:
      return CommandResult::kPending;
    case ::aar::COMMAND_ACCEPTED:
      return CommandResult::kAccepted;
    case ::aar::COMMAND_REJECTED:
      return CommandResult::kRejected;
  }
  return CommandResult::kRejected;
}

Vec3 FromIdl(const ::aar::Vector3& v) noexcept { return Vec3(v.x(), v.y(), v.z()); }

Quat FromIdl(const ::aar::Quaternion& q) noexcept { return Quat(q.w(), q.x(), q.y(), q.z()); }

void ToIdl(const Vec3& v, ::aar::Vector3& out) noexcept {
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
}

void ToIdl(const Quat& q, ::aar::Quaternion& out) noexcept {
  out.w(q.w());
  out.x(q.x());
  out.y(q.y());
  out.z(q.z());
}

::aar::ModelStatus ToIdl(NodeStatus s) noexcept {
  switch (s) {
    case NodeStatus::kRunning:
      return ::aar::MODEL_RUNNING;
    case NodeStatus::kHold:
      return ::aar::MODEL_HOLD;
    case NodeStatus::kFrozen:
      return ::aar::MODEL_FROZEN;
    case NodeStatus::kFault:
      return ::aar::MODEL_FAULT;
    case NodeStatus::kWaiting:
      return ::aar::MODEL_WAITING;
  }
  return ::aar::MODEL_FAULT;
}

NodeStatus FromIdl(::aar::ModelStatus s) noexcept {
  switch (s) {
    case ::aar::MODEL_RUNNING:
      return NodeStatus::kRunning;
    case ::aar::MODEL_HOLD:
      return NodeStatus::kHold;
    case ::aar::MODEL_FROZEN:
      return NodeStatus::kFrozen;
    case ::aar::MODEL_FAULT:
      return NodeStatus::kFault;
    case ::aar::MODEL_WAITING:
      return NodeStatus::kWaiting;
  }
  return NodeStatus::kFault;
}

::aar::CouplingStatus ToIdl(CouplingState s) noexcept {
  switch (s) {
    case CouplingState::kFree:
      return ::aar::COUPLING_FREE;
    case CouplingState::kContact:
      return ::aar::COUPLING_CONTACT;
    case CouplingState::kCoupled:
      return ::aar::COUPLING_COUPLED;
  }
  return ::aar::COUPLING_FREE;
}

CouplingState FromIdl(::aar::CouplingStatus s) noexcept {
  switch (s) {
    case ::aar::COUPLING_FREE:
      return CouplingState::kFree;
    case ::aar::COUPLING_CONTACT:
      return CouplingState::kContact;
    case ::aar::COUPLING_COUPLED:
      return CouplingState::kCoupled;
  }
  return CouplingState::kFree;
}

::aar::CouplingEventKind ToIdl(CouplingEventKind k) noexcept {
  switch (k) {
    case CouplingEventKind::kContact:
      return ::aar::EVENT_CONTACT;
    case CouplingEventKind::kCapture:
      return ::aar::EVENT_CAPTURE;
    case CouplingEventKind::kDisconnect:
      return ::aar::EVENT_DISCONNECT;
    case CouplingEventKind::kBreakaway:
      return ::aar::EVENT_BREAKAWAY;
    case CouplingEventKind::kHoseWhipWarning:
      return ::aar::EVENT_HOSE_WHIP_WARNING;
  }
  return ::aar::EVENT_CONTACT;
}

CouplingEventKind FromIdl(::aar::CouplingEventKind k) noexcept {
  switch (k) {
    case ::aar::EVENT_CONTACT:
      return CouplingEventKind::kContact;
    case ::aar::EVENT_CAPTURE:
      return CouplingEventKind::kCapture;
    case ::aar::EVENT_DISCONNECT:
      return CouplingEventKind::kDisconnect;
    case ::aar::EVENT_BREAKAWAY:
      return CouplingEventKind::kBreakaway;
    case ::aar::EVENT_HOSE_WHIP_WARNING:
      return CouplingEventKind::kHoseWhipWarning;
  }
  return CouplingEventKind::kContact;
}

std::uint16_t Count(int n, int cap) noexcept {
  return static_cast<std::uint16_t>(std::clamp(n, 0, cap));
}

::aar::SimCommand ToIdl(ControlCommand c) noexcept {
  switch (c) {
    case ControlCommand::kReset:
      return ::aar::CMD_RESET;
    case ControlCommand::kFreeze:
      return ::aar::CMD_FREEZE;
    case ControlCommand::kRun:
      return ::aar::CMD_RUN;
    case ControlCommand::kSetHoseExtension:
      return ::aar::CMD_SET_HOSE_EXTENSION;
    case ControlCommand::kLoadParameters:
      return ::aar::CMD_LOAD_PARAMETERS;
  }
  return ::aar::CMD_RUN;
}

bool FromIdl(::aar::SimCommand c, ControlCommand& out) noexcept {
  switch (c) {
    case ::aar::CMD_RESET:
      out = ControlCommand::kReset;
      return true;
    case ::aar::CMD_FREEZE:
      out = ControlCommand::kFreeze;
      return true;
    case ::aar::CMD_RUN:
      out = ControlCommand::kRun;
      return true;
    case ::aar::CMD_SET_HOSE_EXTENSION:
      out = ControlCommand::kSetHoseExtension;
      return true;
    case ::aar::CMD_LOAD_PARAMETERS:
      out = ControlCommand::kLoadParameters;
      return true;
  }
  return false;
}

}  // namespace

const char* NodeStatusName(NodeStatus status) noexcept {
  switch (status) {
    case NodeStatus::kRunning:
      return "running";
    case NodeStatus::kHold:
      return "hold";
    case NodeStatus::kFrozen:
      return "frozen";
    case NodeStatus::kFault:
      return "fault";
    case NodeStatus::kWaiting:
      return "waiting";
  }
  return "fault";
}

AircraftSample FromAircraftState(const ::aar::AircraftState& in, std::int64_t source_time_ns,
                                 std::int64_t received_ns) noexcept {
  AircraftSample s;
  s.id = in.aircraft_id();
  switch (in.role()) {
    case ::aar::ROLE_TANKER:
      s.role = AircraftRole::kTanker;
      break;
    case ::aar::ROLE_RECEIVER:
      s.role = AircraftRole::kReceiver;
      break;
    default:
      s.role = AircraftRole::kUnknown;  // a value outside the enum: rejected as a bad role
      break;
  }
  s.sim_time_s = in.sim_time_s();
  s.sequence = in.sequence_number();
  s.p_WB = FromIdl(in.p_WB_m());
  s.v_WB = FromIdl(in.v_WB_mps());
  s.a_WB = FromIdl(in.a_WB_mps2());
  s.q_WB = FromIdl(in.q_WB());
  s.w_WB_B = FromIdl(in.w_WB_B_radps());
  s.true_airspeed_mps = in.true_airspeed_mps();
  s.alpha_rad = in.alpha_rad();
  s.beta_rad = in.beta_rad();
  s.pressure_altitude_m = in.pressure_altitude_m();
  s.source_time_ns = source_time_ns;
  s.received_ns = received_ns;
  return s;
}

void ToAircraftState(const AircraftSample& in, ::aar::AircraftState& out) noexcept {
  out.aircraft_id(in.id);
  switch (in.role) {
    case AircraftRole::kTanker:
      out.role(::aar::ROLE_TANKER);
      break;
    case AircraftRole::kReceiver:
      out.role(::aar::ROLE_RECEIVER);
      break;
    case AircraftRole::kUnknown:
      out.role(static_cast<::aar::AircraftRole>(kUnknownRoleValue));
      break;
  }
  out.sim_time_s(in.sim_time_s);
  out.sequence_number(in.sequence);
  ToIdl(in.p_WB, out.p_WB_m());
  ToIdl(in.v_WB, out.v_WB_mps());
  ToIdl(in.a_WB, out.a_WB_mps2());
  ToIdl(in.q_WB, out.q_WB());
  ToIdl(in.w_WB_B, out.w_WB_B_radps());
  out.true_airspeed_mps(in.true_airspeed_mps);
  out.alpha_rad(in.alpha_rad);
  out.beta_rad(in.beta_rad);
  out.pressure_altitude_m(in.pressure_altitude_m);
}

void ToHoseState(const HoseStateRecord& in, std::uint32_t hose_id, ::aar::HoseState& out) noexcept {
  const SimOutputs& o = in.outputs;
  out.hose_id(hose_id);
  out.model_revision(o.model_revision);
  out.sim_time_s(o.sim_time_s);
  out.frame(in.frame);
  out.tanker_sequence(in.tanker.sequence);
  out.tanker_sim_time_s(in.tanker.sim_time_s);
  out.tanker_source_time_ns(in.tanker.source_time_ns);
  out.receiver_id(in.receiver_id);
  out.receiver_sequence(in.receiver.sequence);
  out.receiver_sim_time_s(in.receiver.sim_time_s);
  out.step_done_time_ns(in.step_done_time_ns);
  ToIdl(o.p_WH, out.p_WH_m());
  ToIdl(o.q_WA, out.q_WA());
  ToIdl(o.v_WH, out.v_WH_mps());
  const auto& ct = o.coefficients[0];
  const auto& cn = o.coefficients[1];
  const auto& cb = o.coefficients[2];
  constexpr int kCap = static_cast<int>(::aar::MAX_MODES);
  out.n_tangent(Count(ct.n, kCap));
  out.n_normal(Count(cn.n, kCap));
  out.n_binormal(Count(cb.n, kCap));
  for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
    out.c_tangent_m()[k] = ct.c[k];
    out.c_normal_m()[k] = cn.c[k];
    out.c_binormal_m()[k] = cb.c[k];
    out.c_dot_tangent_mps()[k] = ct.c_dot[k];
    out.c_dot_normal_mps()[k] = cn.c_dot[k];
    out.c_dot_binormal_mps()[k] = cb.c_dot[k];
  }
  ToIdl(o.p_WD, out.p_WD_m());
  ToIdl(o.q_WD, out.q_WD());
  ToIdl(o.v_WD, out.v_WD_mps());
  ToIdl(o.w_WD_D, out.w_WD_D_radps());
  out.hose_length_m(o.hose_length_m);
  out.tension_root_N(o.tension_root_N);
  out.coupling(ToIdl(o.coupling));
  out.status(ToIdl(in.status));
}

HoseStateRecord FromHoseState(const ::aar::HoseState& in) noexcept {
  HoseStateRecord r;
  SimOutputs& o = r.outputs;
  o.model_revision = in.model_revision();
  o.sim_time_s = in.sim_time_s();
  o.frame = in.frame();
  r.frame = in.frame();
  r.tanker.sequence = in.tanker_sequence();
  r.tanker.sim_time_s = in.tanker_sim_time_s();
  r.tanker.source_time_ns = in.tanker_source_time_ns();
  r.receiver_id = in.receiver_id();
  r.receiver.sequence = in.receiver_sequence();
  r.receiver.sim_time_s = in.receiver_sim_time_s();
  r.step_done_time_ns = in.step_done_time_ns();
  o.p_WH = FromIdl(in.p_WH_m());
  o.q_WA = FromIdl(in.q_WA());
  o.v_WH = FromIdl(in.v_WH_mps());
  o.coefficients[0].n = in.n_tangent();
  o.coefficients[1].n = in.n_normal();
  o.coefficients[2].n = in.n_binormal();
  for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
    o.coefficients[0].c[k] = in.c_tangent_m()[k];
    o.coefficients[1].c[k] = in.c_normal_m()[k];
    o.coefficients[2].c[k] = in.c_binormal_m()[k];
    o.coefficients[0].c_dot[k] = in.c_dot_tangent_mps()[k];
    o.coefficients[1].c_dot[k] = in.c_dot_normal_mps()[k];
    o.coefficients[2].c_dot[k] = in.c_dot_binormal_mps()[k];
  }
  o.p_WD = FromIdl(in.p_WD_m());
  o.q_WD = FromIdl(in.q_WD());
  o.v_WD = FromIdl(in.v_WD_mps());
  o.w_WD_D = FromIdl(in.w_WD_D_radps());
  o.hose_length_m = in.hose_length_m();
  o.tension_root_N = in.tension_root_N();
  o.coupling = FromIdl(in.coupling());
  r.status = FromIdl(in.status());
  return r;
}

void ToHoseModel(const HoseDescriptionData& in, std::uint32_t hose_id, const Vec3& p_DC_D,
                 ::aar::HoseModel& out) noexcept {
  constexpr int kModes = static_cast<int>(::aar::MAX_MODES);
  constexpr int kSamples = static_cast<int>(::aar::MAX_HOSE_SAMPLES);
  out.hose_id(hose_id);
  out.revision(in.revision);
  out.length_m(in.length_m);
  out.basis_kind(in.normal_mode_basis ? ::aar::BASIS_NORMAL_MODES : ::aar::BASIS_EIGENFUNCTIONS);
  out.root_condition(in.root_condition == RootCondition::kClamped ? ::aar::ROOT_CLAMPED
                                                                  : ::aar::ROOT_PINNED);
  out.n_tangent(Count(in.n_modes[0], kModes));
  out.n_normal(Count(in.n_modes[1], kModes));
  out.n_binormal(Count(in.n_modes[2], kModes));
  for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
    out.beta_tangent()[k] = in.beta[0][k];
    out.beta_bending()[k] = in.beta[1][k];
  }
  const std::uint16_t n_samples = Count(in.n_samples, kSamples);
  out.n_samples(n_samples);
  for (std::size_t j = 0; j < ::aar::MAX_HOSE_SAMPLES; ++j) {
    out.s_m()[j] = in.s_m[j];
    ToIdl(in.p_ref_A[j], out.p_ref_A_m()[j]);
    ToIdl(in.frame_A[0][j], out.tangent_A()[j]);
    ToIdl(in.frame_A[1][j], out.normal_A()[j]);
    ToIdl(in.frame_A[2][j], out.binormal_A()[j]);
  }
  for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
    for (std::size_t j = 0; j < ::aar::MAX_HOSE_SAMPLES; ++j) {
      out.basis_tangent()[k][j] = in.basis[0][k][j];
      out.basis_normal()[k][j] = in.basis[1][k][j];
      out.basis_binormal()[k][j] = in.basis[2][k][j];
    }
  }
  ToIdl(p_DC_D, out.p_DC_D_m());
  out.drogue_radius_m(in.drogue_radius_m);
}

HoseDescriptionData FromHoseModel(const ::aar::HoseModel& in) noexcept {
  HoseDescriptionData d;
  d.revision = in.revision();
  d.length_m = in.length_m();
  d.normal_mode_basis = in.basis_kind() == ::aar::BASIS_NORMAL_MODES;
  d.root_condition =
      in.root_condition() == ::aar::ROOT_CLAMPED ? RootCondition::kClamped : RootCondition::kPinned;
  d.n_modes = {in.n_tangent(), in.n_normal(), in.n_binormal()};
  for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
    d.beta[0][k] = in.beta_tangent()[k];
    d.beta[1][k] = in.beta_bending()[k];
    d.beta[2][k] = in.beta_bending()[k];
  }
  d.n_samples = in.n_samples();
  for (std::size_t j = 0; j < ::aar::MAX_HOSE_SAMPLES; ++j) {
    d.s_m[j] = in.s_m()[j];
    d.p_ref_A[j] = FromIdl(in.p_ref_A_m()[j]);
    d.frame_A[0][j] = FromIdl(in.tangent_A()[j]);
    d.frame_A[1][j] = FromIdl(in.normal_A()[j]);
    d.frame_A[2][j] = FromIdl(in.binormal_A()[j]);
  }
  for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
    for (std::size_t j = 0; j < ::aar::MAX_HOSE_SAMPLES; ++j) {
      d.basis[0][k][j] = in.basis_tangent()[k][j];
      d.basis[1][k][j] = in.basis_normal()[k][j];
      d.basis[2][k][j] = in.basis_binormal()[k][j];
    }
  }
  d.drogue_radius_m = in.drogue_radius_m();
  return d;
}

void ToNodeHealth(const HealthRecord& in, std::uint32_t node_id, ::aar::NodeHealth& out) noexcept {
  out.node_id(node_id);
  out.sim_time_s(in.sim_time_s);
  out.frames(in.frames);
  out.period_mean_s(in.period_mean_s);
  out.period_max_s(in.period_max_s);
  out.compute_p50_us(in.compute_p50_us);
  out.compute_p99_us(in.compute_p99_us);
  out.compute_max_us(in.compute_max_us);
  out.wakeup_latency_p50_us(in.wakeup_latency_p50_us);
  out.wakeup_latency_p99_us(in.wakeup_latency_p99_us);
  out.wakeup_latency_max_us(in.wakeup_latency_max_us);
  out.overruns(in.overruns);
  out.skipped_slots(in.skipped_slots);
  out.samples_accepted(in.samples_accepted);
  for (std::size_t i = 0; i < ::aar::REJECT_REASON_COUNT; ++i) {
    out.rejected_by_reason()[i] = in.rejected_by_reason[i];
  }
  out.tanker_input_age_s(in.tanker_input_age_s);
  out.n_receivers(Count(in.n_receivers, static_cast<int>(::aar::MAX_RECEIVERS)));
  for (std::size_t i = 0; i < ::aar::MAX_RECEIVERS; ++i) {
    out.receiver_ids()[i] = in.receiver_ids[i];
    out.receiver_input_age_s()[i] = in.receiver_input_age_s[i];
  }
  out.status(ToIdl(in.status));
  out.hose_states_dropped(in.hose_states_dropped);
  out.work_overruns(in.work_overruns);
  out.blocked_frames(in.blocked_frames);
  out.commands_accepted(in.commands_accepted);
  out.commands_rejected(in.commands_rejected);
  out.last_command_sequence(in.last_command_sequence);
  out.last_command_result(ToIdl(in.last_command_result));
  out.second_writer_samples(in.second_writer_samples);
  out.host_restarts(in.host_restarts);
  out.fault_recoveries(in.fault_recoveries);
}

HealthRecord FromNodeHealth(const ::aar::NodeHealth& in) noexcept {
  HealthRecord r;
  r.sim_time_s = in.sim_time_s();
  r.frames = in.frames();
  r.period_mean_s = in.period_mean_s();
  r.period_max_s = in.period_max_s();
  r.compute_p50_us = in.compute_p50_us();
  r.compute_p99_us = in.compute_p99_us();
  r.compute_max_us = in.compute_max_us();
  r.wakeup_latency_p50_us = in.wakeup_latency_p50_us();
  r.wakeup_latency_p99_us = in.wakeup_latency_p99_us();
  r.wakeup_latency_max_us = in.wakeup_latency_max_us();
  r.overruns = in.overruns();
  r.skipped_slots = in.skipped_slots();
  r.samples_accepted = in.samples_accepted();
  for (std::size_t i = 0; i < ::aar::REJECT_REASON_COUNT; ++i) {
    r.rejected_by_reason[i] = in.rejected_by_reason()[i];
  }
  r.tanker_input_age_s = in.tanker_input_age_s();
  r.n_receivers = in.n_receivers();
  for (std::size_t i = 0; i < ::aar::MAX_RECEIVERS; ++i) {
    r.receiver_ids[i] = in.receiver_ids()[i];
    r.receiver_input_age_s[i] = in.receiver_input_age_s()[i];
  }
  r.status = FromIdl(in.status());
  r.hose_states_dropped = in.hose_states_dropped();
  r.work_overruns = in.work_overruns();
  r.blocked_frames = in.blocked_frames();
  r.commands_accepted = in.commands_accepted();
  r.commands_rejected = in.commands_rejected();
  r.last_command_sequence = in.last_command_sequence();
  r.last_command_result = FromIdl(in.last_command_result());
  r.second_writer_samples = in.second_writer_samples();
  r.host_restarts = in.host_restarts();
  r.fault_recoveries = in.fault_recoveries();
  return r;
}

void ToCouplingEvent(const EventRecord& in, std::uint32_t hose_id,
                     ::aar::CouplingEvent& out) noexcept {
  out.hose_id(hose_id);
  out.event_sequence(in.event_sequence);
  out.sim_time_s(in.sim_time_s);
  out.kind(ToIdl(in.kind));
  out.receiver_id(in.receiver_id);
  out.closure_speed_mps(in.closure_speed_mps);
  ToIdl(in.p_WD, out.p_WD_m());
  out.force_N(in.force_N);
}

EventRecord FromCouplingEvent(const ::aar::CouplingEvent& in) noexcept {
  EventRecord r;
  r.event_sequence = in.event_sequence();
  r.sim_time_s = in.sim_time_s();
  r.kind = FromIdl(in.kind());
  r.receiver_id = in.receiver_id();
  r.closure_speed_mps = in.closure_speed_mps();
  r.p_WD = FromIdl(in.p_WD_m());
  r.force_N = in.force_N();
  return r;
}

bool FromSimControl(const ::aar::SimControl& in, ControlRecord& out) noexcept {
  if (!FromIdl(in.command(), out.command)) return false;
  out.sequence = in.sequence_number();
  out.hose_length_m = in.hose_length_m();
  const auto& text = in.parameter_set();
  std::size_t i = 0;
  for (; i + 1 < out.parameters.size() && i < text.size() && text[i] != '\0'; ++i) {
    out.parameters[i] = text[i];
  }
  out.parameters[i] = '\0';
  return true;
}

void ToSimControl(const ControlRecord& in, std::uint32_t hose_id, ::aar::SimControl& out) noexcept {
  out.hose_id(hose_id);
  out.sequence_number(in.sequence);
  out.command(ToIdl(in.command));
  out.hose_length_m(in.hose_length_m);
  auto& text = out.parameter_set();
  std::size_t i = 0;
  for (; i + 1 < text.size() && i < in.parameters.size() && in.parameters[i] != '\0'; ++i) {
    text[i] = in.parameters[i];
  }
  for (; i < text.size(); ++i) text[i] = '\0';
}

}  // namespace aar::node
