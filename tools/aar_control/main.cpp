/// \file
/// aar_control: sends one operator command to a node over aar/SimControl (reliable), waits
/// until the node's reader has acknowledged it, then until the node's NodeHealth reports the
/// outcome of that command (its sequence number with COMMAND_ACCEPTED or COMMAND_REJECTED; a
/// parameter load's outcome comes once its build is done). A parameter text is checked here
/// first as the node checks it. Exit codes: 0 carried out, 1 refused by the node, no node, or no
/// outcome in time, 2 bad input.

#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <thread>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/app/cli.hpp"
#include "core/app/program.hpp"
#include "node/dds/convert.hpp"
#include "node/dds/participant.hpp"
#include "node/loop/parameter_load.hpp"
#include "node/rt/periodic_schedule.hpp"

namespace {
namespace fdds = eprosima::fastdds::dds;

constexpr auto kPoll = std::chrono::milliseconds(10);

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aar_control: sends one operator command (aar/SimControl) to a node", "aar_control"};
  aar::cli::ConfigOptions config_options;
  aar::cli::AddConfigOptions(app, config_options);
  bool reset = false;
  bool freeze = false;
  bool run = false;
  double hose_length_m = 0.0;
  std::string parameters;
  double timeout_s = 5.0;
  auto* commands = app.add_option_group("command", "exactly one of");
  commands->add_flag("--reset", reset, "back to the steady state");
  commands->add_flag("--freeze", freeze, "hold the hose where it is");
  commands->add_flag("--run", run, "resume after --freeze");
  const CLI::Option* length_option =
      commands->add_option("--hose-length", hose_length_m, "reel the hose to this length [m]")
          ->check(aar::cli::FiniteNumber())
          ->check(CLI::PositiveNumber)
          ->type_name("M");
  commands
      ->add_option("--parameters", parameters,
                   "load parameters: \"key=value;key=value\" (config keys, at most 127 bytes)")
      ->type_name("TEXT");
  commands->require_option(1);
  app.add_option("--timeout", timeout_s, "seconds to wait for the node")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::Range(0.1, 600.0))
      ->type_name("S");
  app.footer(
      "Exit codes: 0 carried out by the node, 1 refused by the node or no outcome in time, 2 bad "
      "input.");
  if (const int code = aar::cli::Parse(app, argc, argv); code >= 0) return code;

  return aar::RunGuarded("aar_control", [&] {
    const aar::Config config = aar::cli::Load(config_options);
    aar::node::ControlRecord record;
    if (reset) {
      record.command = aar::node::ControlCommand::kReset;
    } else if (freeze) {
      record.command = aar::node::ControlCommand::kFreeze;
    } else if (run) {
      record.command = aar::node::ControlCommand::kRun;
    } else if (length_option->count() > 0) {
      record.command = aar::node::ControlCommand::kSetHoseExtension;
      record.hose_length_m = hose_length_m;
    } else {
      if (parameters.size() + 1 > record.parameters.size()) {
        throw aar::InputError("--parameters: " + std::to_string(parameters.size()) +
                              " bytes, at most " + std::to_string(record.parameters.size() - 1));
      }
      // the node's own rules, so that a bad text is bad input here, with its reason
      (void)aar::node::ApplyParameterText(config, parameters);
      record.command = aar::node::ControlCommand::kLoadParameters;
      std::memcpy(record.parameters.data(), parameters.c_str(), parameters.size() + 1);
    }
    // commands of one hose are ordered by their sequence: wall-clock nanoseconds increase from
    // one invocation to the next
    record.sequence = static_cast<std::uint64_t>(aar::node::WallClockNowNs());

    aar::node::Participant participant(config.node.qos_profile, config.node.domain_id);
    fdds::DataWriter* writer = participant.CreateWriter(
        participant.GetTopic(aar::node::kTopicSimControl,
                             fdds::TypeSupport(new aar::SimControlPubSubType)),
        "sim_control_writer");
    fdds::DataReader* health_reader = participant.CreateReader(
        participant.GetTopic(aar::node::kTopicNodeHealth,
                             fdds::TypeSupport(new aar::NodeHealthPubSubType)),
        "node_health_reader");
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    fdds::PublicationMatchedStatus matched;
    while (writer->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK &&
           matched.current_count == 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(kPoll);
    }
    if (matched.current_count == 0) {
      std::fprintf(stderr, "aar_control: no node on domain %d within %.1f s\n",
                   config.node.domain_id, timeout_s);
      return static_cast<int>(aar::kExitFailure);
    }
    auto sample = std::make_unique<aar::SimControl>();
    aar::node::ToSimControl(record, static_cast<std::uint32_t>(config.node.hose_id), *sample);
    if (!writer->write(sample.get())) throw std::runtime_error("cannot write the SimControl");
    const auto left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now());
    const double left_s = left.count() > 0.0 ? left.count() : 0.0;
    const auto whole_s = static_cast<std::int32_t>(left_s);
    const auto nanos = static_cast<std::uint32_t>((left_s - whole_s) * 1e9);
    if (writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(whole_s, nanos)) !=
        ReturnCode_t::RETCODE_OK) {
      std::fprintf(stderr, "aar_control: the node did not acknowledge within %.1f s\n", timeout_s);
      return static_cast<int>(aar::kExitFailure);
    }
    // the outcome: the node's NodeHealth (1 Hz) names the newest command and what became of it
    auto health = std::make_unique<aar::NodeHealth>();
    fdds::SampleInfo info;
    while (std::chrono::steady_clock::now() < deadline) {
      while (health_reader->take_next_sample(health.get(), &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data ||
            health->node_id() != static_cast<std::uint32_t>(config.node.node_id)) {
          continue;
        }
        if (health->last_command_sequence() > record.sequence) {
          std::fprintf(stderr,
                       "aar_control: a later command reached the node first; the outcome of this "
                       "one is not known\n");
          return static_cast<int>(aar::kExitFailure);
        }
        if (health->last_command_sequence() != record.sequence) continue;
        if (health->last_command_result() == aar::COMMAND_REJECTED) {
          std::fprintf(stderr,
                       "aar_control: the node of hose %d refused the command (see its "
                       "log)\n",
                       config.node.hose_id);
          return static_cast<int>(aar::kExitFailure);
        }
        if (health->last_command_result() == aar::COMMAND_ACCEPTED) {
          std::fprintf(stderr, "aar_control: command carried out by the node of hose %d\n",
                       config.node.hose_id);
          return static_cast<int>(aar::kExitOk);
        }
      }
      std::this_thread::sleep_for(kPoll);
    }
    std::fprintf(stderr,
                 "aar_control: the node acknowledged the command but reported no outcome within "
                 "%.1f s\n",
                 timeout_s);
    return static_cast<int>(aar::kExitFailure);
  });
}
