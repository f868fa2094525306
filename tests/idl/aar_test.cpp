// Serialise/deserialise round trips of every type of idl/aar.idl through the generated
// PubSubTypes (the CDR path DDS uses), with every field set to a distinct value.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/config/model_params.hpp"
#include "core/sim/modal_simulator.hpp"
#include "node/dds/convert.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

/// Serialises `in` with `T_PubSub`, deserialises into a fresh sample and returns it.
template <class T, class TPubSub>
T RoundTrip(const T& in) {
  TPubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(const_cast<T*>(&in), &payload));
  T out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

Vector3 V(double x, double y, double z) {
  Vector3 v;
  v.x(x);
  v.y(y);
  v.z(z);
  return v;
}

Quaternion Q(double w, double x, double y, double z) {
  Quaternion q;
  q.w(w);
  q.x(x);
  q.y(y);
  q.z(z);
  return q;
}

TEST(Idl, AircraftStateRoundTrip) {
  AircraftState s;
  s.aircraft_id(7);
  s.role(ROLE_RECEIVER);
  s.sim_time_s(12.5);
  s.sequence_number(123456789012ULL);
  s.p_WB_m(V(1, -2, -3000));
  s.v_WB_mps(V(110, 1, -0.5));
  s.a_WB_mps2(V(0.1, 0.2, 0.3));
  s.q_WB(Q(0.5, 0.5, -0.5, 0.5));
  s.w_WB_B_radps(V(0.01, -0.02, 0.03));
  s.true_airspeed_mps(111.0);
  s.alpha_rad(0.05);
  s.beta_rad(-0.01);
  s.pressure_altitude_m(3048.0);
  EXPECT_TRUE((RoundTrip<AircraftState, AircraftStatePubSubType>(s) == s));
}

TEST(Idl, FrameTickRoundTrip) {
  FrameTick t;
  t.frame(99);
  t.sim_time_s(0.99);
  EXPECT_TRUE((RoundTrip<FrameTick, FrameTickPubSubType>(t) == t));
}

TEST(Idl, SimControlRoundTrip) {
  SimControl c;
  c.hose_id(2);
  c.sequence_number(5);
  c.command(CMD_SET_HOSE_EXTENSION);
  c.hose_length_m(25.0);
  std::strncpy(c.parameter_set().data(), "hose.length_m=25", c.parameter_set().size() - 1);
  EXPECT_TRUE((RoundTrip<SimControl, SimControlPubSubType>(c) == c));
}

TEST(Idl, HoseModelRoundTripIncludingFullArrays) {
  HoseModel m;
  m.hose_id(1);
  m.revision(3);
  m.length_m(30.0);
  m.basis_kind(BASIS_NORMAL_MODES);
  m.root_condition(ROOT_PINNED);
  m.n_tangent(6);
  m.n_normal(12);
  m.n_binormal(12);
  m.n_samples(static_cast<uint16_t>(MAX_HOSE_SAMPLES));
  for (uint32_t k = 0; k < MAX_MODES; ++k) {
    m.beta_tangent()[k] = 0.5 + k;
    m.beta_bending()[k] = 1.875 + k;
    for (uint32_t j = 0; j < MAX_HOSE_SAMPLES; ++j) {
      m.basis_tangent()[k][j] = static_cast<float>(std::sin(0.01 * (k + 1) * j));
      m.basis_normal()[k][j] = static_cast<float>(std::cos(0.01 * (k + 1) * j));
      m.basis_binormal()[k][j] = static_cast<float>(k) - static_cast<float>(j);
    }
  }
  for (uint32_t j = 0; j < MAX_HOSE_SAMPLES; ++j) {
    m.s_m()[j] = 30.0 * j / (MAX_HOSE_SAMPLES - 1);
    m.p_ref_A_m()[j] = V(j, 0.1 * j, 0.2 * j);
    m.tangent_A()[j] = V(1, 0, 0);
    m.normal_A()[j] = V(0, 0, 1);
    m.binormal_A()[j] = V(0, -1, 0);
  }
  m.p_DC_D_m(V(-0.3, 0, 0));
  m.drogue_radius_m(0.305);
  EXPECT_TRUE((RoundTrip<HoseModel, HoseModelPubSubType>(m) == m));
}

TEST(Idl, HoseStateRoundTripIncludingFullArrays) {
  HoseState s;
  s.hose_id(1);
  s.model_revision(3);
  s.sim_time_s(1.25);
  s.frame(125);
  s.tanker_sequence(124);
  s.tanker_sim_time_s(1.24);
  s.tanker_source_time_ns(1'700'000'000'000'000'000LL);
  s.receiver_id(2);
  s.receiver_sequence(77);
  s.receiver_sim_time_s(1.23);
  s.step_done_time_ns(1'700'000'000'000'100'000LL);
  s.p_WH_m(V(1, 2, 3));
  s.q_WA(Q(1, 0, 0, 0));
  s.v_WH_mps(V(110, 0, 0));
  s.n_tangent(6);
  s.n_normal(12);
  s.n_binormal(12);
  for (uint32_t k = 0; k < MAX_MODES; ++k) {
    s.c_tangent_m()[k] = 1e-3 * k;
    s.c_normal_m()[k] = -1e-2 * k;
    s.c_binormal_m()[k] = 1e-1 * k;
    s.c_dot_tangent_mps()[k] = 2e-3 * k;
    s.c_dot_normal_mps()[k] = -2e-2 * k;
    s.c_dot_binormal_mps()[k] = 2e-1 * k;
  }
  s.p_WD_m(V(20, 12, 8));
  s.q_WD(Q(0.9, 0.1, 0.1, 0.1));
  s.v_WD_mps(V(110.1, 0.2, 0.3));
  s.w_WD_D_radps(V(0.1, 0.2, 0.3));
  s.hose_length_m(30.0);
  s.tension_root_N(2500.0);
  s.coupling(COUPLING_COUPLED);
  s.status(MODEL_HOLD);
  EXPECT_TRUE((RoundTrip<HoseState, HoseStatePubSubType>(s) == s));
}

TEST(Idl, CouplingEventRoundTrip) {
  CouplingEvent e;
  e.hose_id(1);
  e.event_sequence(4);
  e.sim_time_s(33.3);
  e.kind(EVENT_BREAKAWAY);
  e.receiver_id(2);
  e.closure_speed_mps(1.5);
  e.p_WD_m(V(1, 2, 3));
  e.force_N(4500.0);
  EXPECT_TRUE((RoundTrip<CouplingEvent, CouplingEventPubSubType>(e) == e));
}

/// The loop's timing and input fields that NodeHealth and NodeHealth2 share, each its own value.
template <class Health>
void SetLoopFields(Health& h) {
  h.node_id(1);
  h.sim_time_s(60.0);
  h.frames(6000);
  h.period_mean_s(0.01);
  h.period_max_s(0.012);
  h.compute_p50_us(20);
  h.compute_p99_us(40);
  h.compute_max_us(90);
  h.wakeup_latency_p50_us(50);
  h.wakeup_latency_p99_us(300);
  h.wakeup_latency_max_us(2000);
  h.overruns(1);
  h.skipped_slots(2);
  h.samples_accepted(12000);
  for (uint32_t r = 0; r < REJECT_REASON_COUNT; ++r) h.rejected_by_reason()[r] = r * 10 + 1;
  h.tanker_input_age_s(0.004);
}

TEST(Idl, NodeHealthRoundTrip) {
  NodeHealth h;
  SetLoopFields(h);
  h.n_receivers(2);
  h.receiver_ids()[0] = 2;
  h.receiver_ids()[1] = 3;
  h.receiver_input_age_s()[0] = 0.01;
  h.receiver_input_age_s()[1] = 0.02;
  h.status(MODEL_RUNNING);
  h.hose_states_dropped(0);
  EXPECT_TRUE((RoundTrip<NodeHealth, NodeHealthPubSubType>(h) == h));
}

TEST(Idl, NodeHealth2RoundTrip) {
  // every member set to a value of its own, so that a member the type support drops or swaps
  // with a neighbour of the same type fails the comparison
  NodeHealth2 h;
  SetLoopFields(h);
  h.n_receivers(MAX_RECEIVERS);
  for (uint32_t r = 0; r < MAX_RECEIVERS; ++r) {
    h.receiver_ids()[r] = r + 2;
    h.receiver_input_age_s()[r] = 0.01 * (r + 1);
  }
  h.status(MODEL_RUNNING);
  h.hose_states_dropped(3);
  h.work_overruns(4);
  h.blocked_frames(5);
  h.commands_accepted(6);
  h.commands_rejected(7);
  h.last_command_sequence(8);
  h.last_command_result(COMMAND_REJECTED);
  h.second_writer_samples(9);
  h.host_restarts(10);
  h.fault_recoveries(11);
  h.contacts(12);
  h.captures(13);
  h.disconnects(14);
  h.breakaways(15);
  h.whip_warnings(16);
  h.missed_approaches(17);
  h.dropped_events(18);
  h.coupled_peak_tension_N(5123.5);
  const NodeHealth2 back = RoundTrip<NodeHealth2, NodeHealth2PubSubType>(h);
  EXPECT_TRUE(back == h);
  EXPECT_EQ(back.missed_approaches(), 17u);
  EXPECT_EQ(back.coupled_peak_tension_N(), 5123.5);
}

// the literal array bounds of the IDL agree with the named constants
static_assert(std::tuple_size_v<std::remove_cvref_t<decltype(HoseState().c_normal_m())>> ==
              MAX_MODES);
static_assert(std::tuple_size_v<std::remove_cvref_t<decltype(HoseModel().beta_bending())>> ==
              MAX_MODES);
static_assert(std::tuple_size_v<std::remove_cvref_t<decltype(HoseModel().s_m())>> ==
              MAX_HOSE_SAMPLES);
static_assert(std::tuple_size_v<std::remove_cvref_t<decltype(HoseModel().basis_normal())>> ==
              MAX_MODES);
static_assert(std::tuple_size_v<std::remove_cvref_t<decltype(HoseModel().basis_normal()[0])>> ==
              MAX_HOSE_SAMPLES);
static_assert(std::tuple_size_v<std::remove_cvref_t<decltype(NodeHealth().receiver_ids())>> ==
              MAX_RECEIVERS);
static_assert(std::tuple_size_v<std::remove_cvref_t<decltype(NodeHealth().rejected_by_reason())>> ==
              REJECT_REASON_COUNT);
static_assert(REJECT_OTHER + 1 == REJECT_REASON_COUNT);

TEST(Idl, HoseStateFitsOneUdpDatagram) {
  // HoseState goes out every frame best effort: it must not need fragmentation (64 KB datagram)
  constexpr uint32_t kMaxUnfragmentedBytes = 65000;
  EXPECT_LT(HoseStatePubSubType().m_typeSize, kMaxUnfragmentedBytes);
  EXPECT_LT(AircraftStatePubSubType().m_typeSize, kMaxUnfragmentedBytes);
}

// --- the comments of the contract ------------------------------------------------------------

/// One member of a struct of idl/aar.idl with its comment (trailing and continuation lines).
struct IdlField {
  std::string type_name;  // the struct
  std::string name;
  std::string comment;
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<IdlField> IdlFields() {
  std::vector<IdlField> fields;
  std::istringstream in(ReadText(std::string(AAR_SOURCE_DIR) + "/idl/aar.idl"));
  const std::regex struct_begin(R"(^\s*struct\s+(\w+)\s*\{)");
  const std::regex member(R"(^\s*(@key\s+)?[\w ]+?\s+(\w+)(\[\d+\])*\s*;\s*(//(.*))?$)");
  const std::regex continuation(R"(^\s*//(.*)$)");
  std::string current;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, struct_begin)) {
      current = m[1];
    } else if (line.find("};") != std::string::npos) {
      current.clear();
    } else if (!current.empty() && std::regex_match(line, m, member)) {
      fields.push_back({current, m[2], m[5]});
    } else if (!current.empty() && !fields.empty() && std::regex_match(line, m, continuation)) {
      fields.back().comment += " " + std::string(m[1]);
    }
  }
  return fields;
}

/// The unit a name's suffix states (DESIGN.md §3), "-" for a name without one.
std::string UnitOfName(const std::string& name) {
  static const std::vector<std::pair<std::string, std::string>> suffixes = {
      {"_mps2", "m/s^2"}, {"_mps", "m/s"}, {"_radps", "rad/s"}, {"_rad", "rad"}, {"_ns", "ns"},
      {"_us", "us"},      {"_m", "m"},     {"_s", "s"},         {"_N", "N"}};
  for (const auto& [suffix, unit] : suffixes) {
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      return unit;
    }
  }
  return "-";
}

TEST(Idl, EveryFieldStatesTheUnitItsNameCarries) {
  const std::vector<IdlField> fields = IdlFields();
  // the eight topic types have 148 fields, their two helper structs 7: a parse that found fewer
  // than 100 is wrong
  constexpr std::size_t kMinFields = 100;
  ASSERT_GT(fields.size(), kMinFields);
  const std::regex bracket(R"(\[([^\]]+)\]\s*$)");
  for (const IdlField& f : fields) {
    if (f.type_name == "Vector3" || f.type_name == "Quaternion") continue;  // components
    std::smatch m;
    ASSERT_TRUE(std::regex_search(f.comment, m, bracket))
        << f.type_name << "." << f.name << ": no [unit] at the end of its comment";
    const std::string unit = m[1];
    const std::string expected = UnitOfName(f.name);
    // a time stamp may say what it counts from ("[ns since epoch]")
    EXPECT_EQ(unit.substr(0, expected.size()), expected) << f.type_name << "." << f.name;
    if (expected != "ns") {
      EXPECT_EQ(unit, expected) << f.type_name << "." << f.name;
    }
  }
}

/// Where the code declares what an IDL field carries: the header, the struct ("" for a name in
/// backquotes in the header's prose) and the member.
struct CodeMember {
  std::string file;
  std::string type_name;
  std::string member;
};

/// The unit in brackets and the frame letters the code states for `m` ("" when not found).
std::pair<std::string, std::string> CodeUnit(const CodeMember& m) {
  const std::string text = ReadText(std::string(AAR_SOURCE_DIR) + "/" + m.file);
  const std::regex last_bracket(R"(\[([^\]]+)\][^\[]*$)");
  std::smatch found;
  if (m.type_name.empty()) {  // prose: the first bracket after the name
    const std::size_t at = text.find("`" + m.member + "`");
    if (at == std::string::npos) return {};
    const std::size_t open = text.find('[', at);
    const std::size_t close = text.find(']', open);
    return {text.substr(open + 1, close - open - 1), m.member};
  }
  const std::regex begin("struct " + m.type_name + R"(\b[^;{]*\{)");
  if (!std::regex_search(text, found, begin)) return {};
  const std::size_t start = static_cast<std::size_t>(found.position(0));
  const std::string block = text.substr(start, text.find("\n};", start) - start);
  std::vector<std::string> lines;
  std::istringstream in(block);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const std::regex declaration("\\b" + m.member + R"(\s*(=|\{|;))");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::size_t text_start = lines[i].find_first_not_of(' ');
    if (!std::regex_search(lines[i], declaration) || text_start == std::string::npos ||
        lines[i].compare(text_start, 3, "///") == 0) {
      continue;
    }
    std::string comment;
    const std::size_t trailing = lines[i].find("///<");
    if (trailing != std::string::npos) {
      comment = lines[i].substr(trailing);
    } else {  // the /// lines above (above the type's own line when it wraps)
      std::size_t j = i;
      auto is_doc = [&](std::size_t k) {
        return lines[k].find_first_not_of(' ') != std::string::npos &&
               lines[k].compare(lines[k].find_first_not_of(' '), 3, "///") == 0;
      };
      if (j > 0 && !is_doc(j - 1)) --j;
      while (j > 0 && is_doc(j - 1)) comment = lines[--j] + " " + comment;
    }
    if (std::regex_search(comment, found, last_bracket)) return {found[1], m.member};
    return {"", m.member};
  }
  return {};
}

/// The frame letters of a name: its upper-case parts before the unit (p_WD_m: "WD D").
std::string FrameLetters(std::string name) {
  if (UnitOfName(name) != "-") name.erase(name.rfind('_'));
  std::string letters;
  std::istringstream parts(name);
  for (std::string token; std::getline(parts, token, '_');) {
    if (!token.empty() &&
        std::all_of(token.begin(), token.end(), [](char c) { return c >= 'A' && c <= 'Z'; })) {
      letters += (letters.empty() ? "" : " ") + token;
    }
  }
  return letters;
}

TEST(Idl, EveryFieldHasTheUnitAndFramesOfTheCodeItIsConvertedFrom) {
  // node/dds/convert.cpp copies each field from or to these members; a field's code member is
  // found by its name (with or without the unit suffix) in the structs listed for its type,
  // or named below where the two names differ
  const std::map<std::string, std::vector<std::pair<std::string, std::string>>> structs = {
      {"AircraftState",
       {{"node/input/aircraft_input.hpp", "AircraftSample"},
        {"core/sim/sim_io.hpp", "AircraftKinematics"}}},
      {"FrameTick", {{"node/loop/node_loop.hpp", "TickRecord"}}},
      {"SimControl", {{"node/loop/records.hpp", "ControlRecord"}}},
      {"HoseModel", {{"core/sim/sim_io.hpp", "HoseDescriptionData"}}},
      {"HoseState",
       {{"node/loop/records.hpp", "HoseStateRecord"}, {"core/sim/sim_io.hpp", "SimOutputs"}}},
      {"CouplingEvent", {{"node/loop/records.hpp", "EventRecord"}}},
      {"NodeHealth", {{"node/loop/records.hpp", "HealthRecord"}}},
      {"NodeHealth2",
       {{"node/loop/records.hpp", "HealthRecord"}, {"core/drogue/docking.hpp", "DockingCounters"}}},
  };
  const std::string sim_io = "core/sim/sim_io.hpp";
  const std::string records = "node/loop/records.hpp";
  const std::string config = "core/config/config.hpp";
  const CodeMember hose_key{config, "NodeConfig", "hose_id"};
  const CodeMember stamp_sequence{records, "InputStamp", "sequence"};
  const CodeMember stamp_time{records, "InputStamp", "sim_time_s"};
  const CodeMember count{sim_io, "DirectionCoefficients", "n"};
  const CodeMember coefficient{sim_io, "DirectionCoefficients", "c"};
  const CodeMember rate{sim_io, "DirectionCoefficients", "c_dot"};
  const CodeMember frame_vector{sim_io, "HoseDescriptionData", "frame_A"};
  const CodeMember basis{sim_io, "HoseDescriptionData", "basis"};
  const std::map<std::string, CodeMember> named = {
      {"AircraftState.aircraft_id", {"node/input/aircraft_input.hpp", "AircraftSample", "id"}},
      {"AircraftState.sequence_number",
       {"node/input/aircraft_input.hpp", "AircraftSample", "sequence"}},
      {"SimControl.hose_id", hose_key},
      {"SimControl.sequence_number", {records, "ControlRecord", "sequence"}},
      {"SimControl.parameter_set", {records, "ControlRecord", "parameters"}},
      {"HoseModel.hose_id", hose_key},
      {"HoseModel.basis_kind", {sim_io, "HoseDescriptionData", "normal_mode_basis"}},
      {"HoseModel.n_tangent", {sim_io, "HoseDescriptionData", "n_modes"}},
      {"HoseModel.n_normal", {sim_io, "HoseDescriptionData", "n_modes"}},
      {"HoseModel.n_binormal", {sim_io, "HoseDescriptionData", "n_modes"}},
      {"HoseModel.beta_tangent", {sim_io, "HoseDescriptionData", "beta"}},
      {"HoseModel.beta_bending", {sim_io, "HoseDescriptionData", "beta"}},
      {"HoseModel.tangent_A", frame_vector},
      {"HoseModel.normal_A", frame_vector},
      {"HoseModel.binormal_A", frame_vector},
      {"HoseModel.basis_tangent", basis},
      {"HoseModel.basis_normal", basis},
      {"HoseModel.basis_binormal", basis},
      {"HoseModel.p_DC_D_m", {"node/dds/convert.hpp", "", "p_DC_D"}},
      {"HoseState.hose_id", hose_key},
      {"HoseState.tanker_sequence", stamp_sequence},
      {"HoseState.tanker_sim_time_s", stamp_time},
      {"HoseState.tanker_source_time_ns", {records, "InputStamp", "source_time_ns"}},
      {"HoseState.receiver_sequence", stamp_sequence},
      {"HoseState.receiver_sim_time_s", stamp_time},
      {"HoseState.n_tangent", count},
      {"HoseState.n_normal", count},
      {"HoseState.n_binormal", count},
      {"HoseState.c_tangent_m", coefficient},
      {"HoseState.c_normal_m", coefficient},
      {"HoseState.c_binormal_m", coefficient},
      {"HoseState.c_dot_tangent_mps", rate},
      {"HoseState.c_dot_normal_mps", rate},
      {"HoseState.c_dot_binormal_mps", rate},
      {"CouplingEvent.hose_id", hose_key},
      {"NodeHealth.node_id", {config, "NodeConfig", "node_id"}},
      {"NodeHealth2.node_id", {config, "NodeConfig", "node_id"}},
  };
  const std::regex bracket(R"(\[([^\]]+)\]\s*$)");
  int checked = 0;
  for (const IdlField& f : IdlFields()) {
    if (f.type_name == "Vector3" || f.type_name == "Quaternion") continue;
    const std::string id = f.type_name + "." + f.name;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(f.comment, m, bracket)) << id;
    const std::string idl_unit = m[1];
    std::pair<std::string, std::string> code;
    if (const auto it = named.find(id); it != named.end()) {
      code = CodeUnit(it->second);
    } else {
      ASSERT_EQ(structs.count(f.type_name), 1u) << id << ": a type the test does not know";
      std::string stripped = f.name;
      if (UnitOfName(stripped) != "-") stripped.erase(stripped.rfind('_'));
      for (const auto& [file, type] : structs.at(f.type_name)) {
        for (const std::string& member : {f.name, stripped}) {
          if (code.second.empty()) code = CodeUnit({file, type, member});
        }
      }
    }
    ASSERT_FALSE(code.second.empty())
        << id << ": no code member found; name it in this test's table";
    EXPECT_EQ(idl_unit, code.first) << id << " against " << code.second;
    // the frames: what the code's name says is what the IDL's name says
    const std::string code_frames = FrameLetters(code.second);
    if (!code_frames.empty()) {
      EXPECT_EQ(FrameLetters(f.name), code_frames) << id;
    }
    ++checked;
  }
  constexpr int kMinChecked = 100;  // the eight topic types have 148 fields
  EXPECT_GT(checked, kMinChecked);
}

TEST(Idl, EveryFrameOfAFieldNameIsDefinedAsTheCodeDefinesIt) {
  const std::string idl = ReadText(std::string(AAR_SOURCE_DIR) + "/idl/aar.idl");
  const std::string frames = ReadText(std::string(AAR_SOURCE_DIR) + "/core/common/frames.hpp");
  // the frame letters in names (p_WB_m: W and B; w_WD_D_radps: W, D), each defined in the IDL's
  // header and in core/common/frames.hpp
  std::map<char, int> used;
  for (const IdlField& f : IdlFields()) {
    std::string name = f.name;
    const std::string unit = UnitOfName(name);
    if (unit != "-") name.erase(name.rfind('_'));
    std::istringstream parts(name);
    for (std::string token; std::getline(parts, token, '_');) {
      const bool frame_token =
          !token.empty() && token.size() <= 2 &&
          std::all_of(token.begin(), token.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
      if (frame_token) {
        for (char c : token) ++used[c];
      }
    }
  }
  ASSERT_GE(used.size(), 4u);  // at least W, B, H, A, D
  for (const auto& [letter, count] : used) {
    if (letter == 'C') continue;  // C: the coupling point as a point, not a frame (p_DC_D)
    const std::string entry = std::string("//   ") + letter + "  ";
    EXPECT_NE(idl.find(entry), std::string::npos)
        << "frame " << letter << " (used " << count << " times) not defined in the IDL's header";
  }
  // frame A: x forward, y right, z down, in both (the hose trails aft: x < 0)
  const std::string a_idl = idl.substr(idl.find("//   A  "), 260);
  const std::string a_code = frames.substr(frames.find("///  - A "), 400);
  for (const std::string& words : {std::string("x forward"), std::string("z down")}) {
    EXPECT_NE(a_idl.find(words), std::string::npos) << "IDL frame A: " << words;
    EXPECT_NE(a_code.find(words), std::string::npos) << "frames.hpp frame A: " << words;
  }
  EXPECT_EQ(a_idl.find("aft along"), std::string::npos);
  EXPECT_NE(a_idl.find("y right"), std::string::npos);
  // one interpolation rule: the IDL names the header's
  EXPECT_NE(idl.find("Catmull-Rom"), std::string::npos);
  EXPECT_EQ(idl.find("interpolated linearly"), std::string::npos);
  const std::string header = ReadText(std::string(AAR_SOURCE_DIR) + "/tools/ig/aar_hose_ig.h");
  EXPECT_NE(header.find("Catmull-Rom"), std::string::npos);
}

TEST(Idl, TheHoseModelOfTheDefaultHoseTrailsAftInFrameA) {
  // frame A has x forward (the IDL's header): the hose trails aft, x < 0 along it, ending about
  // 28 m behind the exit; a mirrored A would put it ahead of the tanker
  const Config config = LoadConfig(test::TestConfigPath());
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  auto model = std::make_unique<HoseModel>();
  node::ToHoseModel(sim.description(), 1, Vec3::Zero(), *model);
  const std::size_t end = model->n_samples() - 1u;
  // the trail is 93 % to 97 % of the 30 m hose (the steady state's sag and lateral drift)
  constexpr double kMinTrail_m = 25.0;
  for (std::size_t j = 1; j <= end; ++j) EXPECT_LT(model->p_ref_A_m()[j].x(), 0.0) << j;
  EXPECT_LT(model->p_ref_A_m()[end].x(), -kMinTrail_m);
  EXPECT_GT(model->p_ref_A_m()[end].z(), 0.0);  // z down: the basket hangs below the exit
}

}  // namespace
}  // namespace aar
