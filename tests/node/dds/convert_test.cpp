#include "node/dds/convert.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

namespace aar::node {
namespace {

// Conversions copy values: every round trip must return the very same bits (EXPECT_EQ).

AircraftSample MakeSample() {
  AircraftSample s;
  s.id = 7;
  s.role = AircraftRole::kReceiver;
  s.sim_time_s = 12.345;
  s.sequence = 99;
  s.p_WB = Vec3(1.5, -2.25, -3048.125);
  s.v_WB = Vec3(110.0, 0.5, -0.25);
  s.a_WB = Vec3(0.1, -0.2, 0.3);
  s.q_WB = Quat(0.9, 0.1, -0.3, 0.2).normalized();
  s.w_WB_B = Vec3(0.01, 0.02, -0.03);
  s.true_airspeed_mps = 111.0;
  s.alpha_rad = 0.05;
  s.beta_rad = -0.01;
  s.pressure_altitude_m = 3050.0;
  s.source_time_ns = 1'700'000'000'123'456'789;
  s.received_ns = 987'654'321;
  return s;
}

TEST(Convert, AircraftStateRoundTripKeepsEveryField) {
  const AircraftSample s = MakeSample();
  ::aar::AircraftState state;
  ToAircraftState(s, state);
  const AircraftSample back = FromAircraftState(state, s.source_time_ns, s.received_ns);
  EXPECT_EQ(back.id, s.id);
  EXPECT_EQ(back.role, s.role);
  EXPECT_EQ(back.sim_time_s, s.sim_time_s);
  EXPECT_EQ(back.sequence, s.sequence);
  EXPECT_EQ(back.p_WB, s.p_WB);
  EXPECT_EQ(back.v_WB, s.v_WB);
  EXPECT_EQ(back.a_WB, s.a_WB);
  EXPECT_EQ(back.q_WB.coeffs(), s.q_WB.coeffs());
  EXPECT_EQ(back.w_WB_B, s.w_WB_B);
  EXPECT_EQ(back.true_airspeed_mps, s.true_airspeed_mps);
  EXPECT_EQ(back.alpha_rad, s.alpha_rad);
  EXPECT_EQ(back.beta_rad, s.beta_rad);
  EXPECT_EQ(back.pressure_altitude_m, s.pressure_altitude_m);
  EXPECT_EQ(back.source_time_ns, s.source_time_ns);
  EXPECT_EQ(back.received_ns, s.received_ns);
  // the IDL quaternion is scalar first
  EXPECT_EQ(state.q_WB().w(), s.q_WB.w());
  EXPECT_EQ(state.role(), ::aar::ROLE_RECEIVER);
}

HoseStateRecord MakeRecord() {
  HoseStateRecord r;
  r.frame = 1234;
  r.status = NodeStatus::kHold;
  r.tanker = InputStamp{11, 1.25, 1'700'000'000'000'000'001};
  r.receiver_id = 2;
  r.receiver = InputStamp{12, 1.5, 0};
  r.step_done_time_ns = 1'700'000'000'000'000'777;
  SimOutputs& o = r.outputs;
  o.sim_time_s = 12.34;
  o.frame = 1234;
  o.model_revision = 3;
  o.p_WH = Vec3(10.0, 12.4, -3046.7);
  o.q_WA = Quat(0.5, 0.5, -0.5, 0.5);
  o.v_WH = Vec3(110.0, 0.0, 0.1);
  for (int d = 0; d < 3; ++d) {
    auto& c = o.coefficients[static_cast<std::size_t>(d)];
    c.n = 6 + 3 * d;
    for (int k = 0; k < kMaxModesPerDirection; ++k) {
      c.c[static_cast<std::size_t>(k)] = 0.001 * (k + 1) * (d + 1);
      c.c_dot[static_cast<std::size_t>(k)] = -0.01 * (k + 2) * (d + 1);
    }
  }
  o.p_WD = Vec3(-20.0, 12.0, -3040.0);
  o.q_WD = Quat(0.7, 0.1, 0.1, -0.7).normalized();
  o.v_WD = Vec3(109.0, 0.3, -0.2);
  o.w_WD_D = Vec3(0.1, 0.2, 0.3);
  o.hose_length_m = 29.5;
  o.tension_root_N = 3456.25;
  o.coupling = CouplingState::kContact;
  return r;
}

TEST(Convert, HoseStateRoundTripKeepsEveryField) {
  const HoseStateRecord r = MakeRecord();
  auto state = std::make_unique<::aar::HoseState>();
  ToHoseState(r, 5, *state);
  EXPECT_EQ(state->hose_id(), 5u);
  const HoseStateRecord back = FromHoseState(*state);
  EXPECT_EQ(back.frame, r.frame);
  EXPECT_EQ(back.status, r.status);
  EXPECT_EQ(back.tanker.sequence, r.tanker.sequence);
  EXPECT_EQ(back.tanker.sim_time_s, r.tanker.sim_time_s);
  EXPECT_EQ(back.tanker.source_time_ns, r.tanker.source_time_ns);
  EXPECT_EQ(back.receiver_id, r.receiver_id);
  EXPECT_EQ(back.receiver.sequence, r.receiver.sequence);
  EXPECT_EQ(back.receiver.sim_time_s, r.receiver.sim_time_s);
  EXPECT_EQ(back.step_done_time_ns, r.step_done_time_ns);
  const SimOutputs& a = back.outputs;
  const SimOutputs& b = r.outputs;
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.model_revision, b.model_revision);
  EXPECT_EQ(a.p_WH, b.p_WH);
  EXPECT_EQ(a.q_WA.coeffs(), b.q_WA.coeffs());
  EXPECT_EQ(a.v_WH, b.v_WH);
  for (std::size_t d = 0; d < 3; ++d) {
    EXPECT_EQ(a.coefficients[d].n, b.coefficients[d].n);
    EXPECT_EQ(a.coefficients[d].c, b.coefficients[d].c);
    EXPECT_EQ(a.coefficients[d].c_dot, b.coefficients[d].c_dot);
  }
  EXPECT_EQ(a.p_WD, b.p_WD);
  EXPECT_EQ(a.q_WD.coeffs(), b.q_WD.coeffs());
  EXPECT_EQ(a.v_WD, b.v_WD);
  EXPECT_EQ(a.w_WD_D, b.w_WD_D);
  EXPECT_EQ(a.hose_length_m, b.hose_length_m);
  EXPECT_EQ(a.tension_root_N, b.tension_root_N);
  EXPECT_EQ(a.coupling, b.coupling);
}

TEST(Convert, EveryStatusMapsToItsOwnIdlValueAndBack) {
  for (NodeStatus s : {NodeStatus::kRunning, NodeStatus::kHold, NodeStatus::kFrozen,
                       NodeStatus::kFault, NodeStatus::kWaiting}) {
    HoseStateRecord r;
    r.status = s;
    ::aar::HoseState state;
    ToHoseState(r, 1, state);
    EXPECT_EQ(static_cast<int>(state.status()), static_cast<int>(s)) << NodeStatusName(s);
    EXPECT_EQ(FromHoseState(state).status, s);
  }
  for (CouplingState c : {CouplingState::kFree, CouplingState::kContact, CouplingState::kCoupled}) {
    HoseStateRecord r;
    r.outputs.coupling = c;
    ::aar::HoseState state;
    ToHoseState(r, 1, state);
    EXPECT_EQ(FromHoseState(state).outputs.coupling, c);
  }
}

std::unique_ptr<HoseDescriptionData> MakeDescription() {
  auto d = std::make_unique<HoseDescriptionData>();
  d->revision = 4;
  d->length_m = 30.0;
  d->normal_mode_basis = true;
  d->root_condition = RootCondition::kClamped;
  d->n_modes = {6, 12, 12};
  for (std::size_t k = 0; k < static_cast<std::size_t>(kMaxModesPerDirection); ++k) {
    d->beta[0][k] = 1.5 * static_cast<double>(k + 1);
    d->beta[1][k] = 2.5 * static_cast<double>(k + 1);
    d->beta[2][k] = d->beta[1][k];  // the IDL carries one bending set for both directions
  }
  d->n_samples = 65;
  for (std::size_t j = 0; j < static_cast<std::size_t>(kMaxDescriptionSamples); ++j) {
    const double s = 30.0 * static_cast<double>(j) / 64.0;
    d->s_m[j] = s;
    d->p_ref_A[j] = Vec3(-s, 0.01 * s, 0.2 * s);
    d->frame_A[0][j] = Vec3(-1.0, 0.0, 0.0);
    d->frame_A[1][j] = Vec3(0.0, 0.0, 1.0);
    d->frame_A[2][j] = Vec3(0.0, 1.0, 0.0);
    for (std::size_t k = 0; k < static_cast<std::size_t>(kMaxModesPerDirection); ++k) {
      for (std::size_t dir = 0; dir < 3; ++dir) {
        d->basis[dir][k][j] = static_cast<float>(
            std::sin(0.1 * static_cast<double>(k + 1) * s + static_cast<double>(dir)));
      }
    }
  }
  d->drogue_radius_m = 0.305;
  return d;
}

TEST(Convert, HoseModelRoundTripKeepsEveryField) {
  const auto d = MakeDescription();
  auto model = std::make_unique<::aar::HoseModel>();
  ToHoseModel(*d, 9, Vec3(-0.05, 0.0, 0.0), *model);
  EXPECT_EQ(model->hose_id(), 9u);
  EXPECT_EQ(model->p_DC_D_m().x(), -0.05);
  EXPECT_EQ(model->basis_kind(), ::aar::BASIS_NORMAL_MODES);
  EXPECT_EQ(model->root_condition(), ::aar::ROOT_CLAMPED);
  const auto back = std::make_unique<HoseDescriptionData>(FromHoseModel(*model));
  EXPECT_EQ(back->revision, d->revision);
  EXPECT_EQ(back->length_m, d->length_m);
  EXPECT_EQ(back->normal_mode_basis, d->normal_mode_basis);
  EXPECT_EQ(back->root_condition, d->root_condition);
  EXPECT_EQ(back->n_modes, d->n_modes);
  EXPECT_EQ(back->beta, d->beta);
  EXPECT_EQ(back->n_samples, d->n_samples);
  EXPECT_EQ(back->s_m, d->s_m);
  EXPECT_EQ(back->p_ref_A, d->p_ref_A);
  EXPECT_EQ(back->frame_A, d->frame_A);
  EXPECT_EQ(back->basis, d->basis);
  EXPECT_EQ(back->drogue_radius_m, d->drogue_radius_m);
}

TEST(Convert, HealthRoundTripKeepsEveryField) {
  HealthRecord h;
  h.sim_time_s = 3.5;
  h.frames = 350;
  h.period_mean_s = 0.01;
  h.period_max_s = 0.012;
  h.compute_p50_us = 20.5;
  h.compute_p99_us = 40.25;
  h.compute_max_us = 90.0;
  h.wakeup_latency_p50_us = 50.0;
  h.wakeup_latency_p99_us = 150.0;
  h.wakeup_latency_max_us = 950.0;
  h.overruns = 2;
  h.skipped_slots = 3;
  h.samples_accepted = 700;
  for (std::size_t i = 0; i < h.rejected_by_reason.size(); ++i) h.rejected_by_reason[i] = 10 + i;
  h.tanker_input_age_s = 0.004;
  h.n_receivers = 2;
  h.receiver_ids = {2, 3, 0, 0, 0, 0, 0, 0};
  h.receiver_input_age_s = {0.01, -1.0, 0, 0, 0, 0, 0, 0};
  h.status = NodeStatus::kFrozen;
  h.hose_states_dropped = 4;
  h.work_overruns = 1;
  h.blocked_frames = 5;
  h.commands_accepted = 6;
  h.commands_rejected = 7;
  h.last_command_sequence = 8;
  h.last_command_result = CommandResult::kRejected;
  h.second_writer_samples = 9;
  h.host_restarts = 10;
  h.fault_recoveries = 11;
  ::aar::NodeHealth sample;
  ToNodeHealth(h, 3, sample);
  EXPECT_EQ(sample.node_id(), 3u);
  const HealthRecord b = FromNodeHealth(sample);
  EXPECT_EQ(b.sim_time_s, h.sim_time_s);
  EXPECT_EQ(b.frames, h.frames);
  EXPECT_EQ(b.period_mean_s, h.period_mean_s);
  EXPECT_EQ(b.period_max_s, h.period_max_s);
  EXPECT_EQ(b.compute_p50_us, h.compute_p50_us);
  EXPECT_EQ(b.compute_p99_us, h.compute_p99_us);
  EXPECT_EQ(b.compute_max_us, h.compute_max_us);
  EXPECT_EQ(b.wakeup_latency_p50_us, h.wakeup_latency_p50_us);
  EXPECT_EQ(b.wakeup_latency_p99_us, h.wakeup_latency_p99_us);
  EXPECT_EQ(b.wakeup_latency_max_us, h.wakeup_latency_max_us);
  EXPECT_EQ(b.overruns, h.overruns);
  EXPECT_EQ(b.skipped_slots, h.skipped_slots);
  EXPECT_EQ(b.samples_accepted, h.samples_accepted);
  EXPECT_EQ(b.rejected_by_reason, h.rejected_by_reason);
  EXPECT_EQ(b.tanker_input_age_s, h.tanker_input_age_s);
  EXPECT_EQ(b.n_receivers, h.n_receivers);
  EXPECT_EQ(b.receiver_ids, h.receiver_ids);
  EXPECT_EQ(b.receiver_input_age_s, h.receiver_input_age_s);
  EXPECT_EQ(b.status, h.status);
  EXPECT_EQ(b.hose_states_dropped, h.hose_states_dropped);
  EXPECT_EQ(b.work_overruns, h.work_overruns);
  EXPECT_EQ(b.blocked_frames, h.blocked_frames);
  EXPECT_EQ(b.commands_accepted, h.commands_accepted);
  EXPECT_EQ(b.commands_rejected, h.commands_rejected);
  EXPECT_EQ(b.last_command_sequence, h.last_command_sequence);
  EXPECT_EQ(b.last_command_result, h.last_command_result);
  EXPECT_EQ(b.second_writer_samples, h.second_writer_samples);
  EXPECT_EQ(b.host_restarts, h.host_restarts);
  EXPECT_EQ(b.fault_recoveries, h.fault_recoveries);
  for (const CommandResult r : {CommandResult::kNone, CommandResult::kPending,
                                CommandResult::kAccepted, CommandResult::kRejected}) {
    h.last_command_result = r;
    ToNodeHealth(h, 3, sample);
    EXPECT_EQ(FromNodeHealth(sample).last_command_result, r);
  }
}

TEST(Convert, ARoleOutsideTheEnumIsUnknownNeverTheTanker) {
  ::aar::AircraftState state;
  state.role(static_cast<::aar::AircraftRole>(7));
  EXPECT_EQ(FromAircraftState(state, 0, 0).role, AircraftRole::kUnknown);
  AircraftSample s;
  s.role = AircraftRole::kUnknown;
  ToAircraftState(s, state);
  EXPECT_EQ(FromAircraftState(state, 0, 0).role, AircraftRole::kUnknown);
}

TEST(Convert, CouplingEventRoundTripKeepsEveryField) {
  for (CouplingEventKind kind :
       {CouplingEventKind::kContact, CouplingEventKind::kCapture, CouplingEventKind::kDisconnect,
        CouplingEventKind::kBreakaway, CouplingEventKind::kHoseWhipWarning}) {
    EventRecord e;
    e.event_sequence = 17;
    e.sim_time_s = 41.5;
    e.kind = kind;
    e.receiver_id = 2;
    e.closure_speed_mps = 1.25;
    e.p_WD = Vec3(1.0, 2.0, -3000.0);
    e.force_N = 400.0;
    ::aar::CouplingEvent sample;
    ToCouplingEvent(e, 6, sample);
    EXPECT_EQ(sample.hose_id(), 6u);
    const EventRecord b = FromCouplingEvent(sample);
    EXPECT_EQ(b.event_sequence, e.event_sequence);
    EXPECT_EQ(b.sim_time_s, e.sim_time_s);
    EXPECT_EQ(b.kind, e.kind);
    EXPECT_EQ(b.receiver_id, e.receiver_id);
    EXPECT_EQ(b.closure_speed_mps, e.closure_speed_mps);
    EXPECT_EQ(b.p_WD, e.p_WD);
    EXPECT_EQ(b.force_N, e.force_N);
  }
}

TEST(Convert, SimControlRoundTripKeepsEveryCommandAndCutsAnOverlongText) {
  for (ControlCommand c : {ControlCommand::kReset, ControlCommand::kFreeze, ControlCommand::kRun,
                           ControlCommand::kSetHoseExtension, ControlCommand::kLoadParameters}) {
    ControlRecord in;
    in.sequence = 42;
    in.command = c;
    in.hose_length_m = 21.5;
    const char text[] = "hose.normal_drag_coefficient=1.1;drogue.mass_kg=30";
    std::copy(std::begin(text), std::end(text), in.parameters.begin());
    ::aar::SimControl sample;
    ToSimControl(in, 3, sample);
    EXPECT_EQ(sample.hose_id(), 3u);
    ControlRecord out;
    ASSERT_TRUE(FromSimControl(sample, out));
    EXPECT_EQ(out.sequence, in.sequence);
    EXPECT_EQ(out.command, in.command);
    EXPECT_EQ(out.hose_length_m, in.hose_length_m);
    EXPECT_STREQ(out.parameters.data(), text);
  }
  // a remote text without its NUL is cut to fit, never read past
  ::aar::SimControl sample;
  sample.command(::aar::CMD_LOAD_PARAMETERS);
  sample.parameter_set().fill('x');
  ControlRecord out;
  ASSERT_TRUE(FromSimControl(sample, out));
  EXPECT_EQ(std::string(out.parameters.data()).size(), out.parameters.size() - 1);
}

}  // namespace
}  // namespace aar::node
