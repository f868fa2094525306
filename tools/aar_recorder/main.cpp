/// \file
/// aar_recorder: subscribes to every output topic of aar_node and writes CSV files into a folder:
/// hose_state.csv (one row per HoseState, coefficients at full precision), events.csv
/// (CouplingEvent), health.csv (NodeHealth), health2.csv (NodeHealth2: NodeHealth's columns, the
/// tracked receivers and the docking history), and with --points N hose_points.csv: the hose
/// rebuilt at N points per HoseState by tools/ig/aar_hose_ig.h from the HoseModel, as an image
/// generator would. Runs until --duration has passed or SIGINT/SIGTERM. Exit codes: 0 ok, 2 bad
/// input.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/app/cli.hpp"
#include "core/app/program.hpp"
#include "node/app/stop_signal.hpp"
#include "node/dds/convert.hpp"
#include "node/dds/participant.hpp"
#include "node/rt/periodic_schedule.hpp"
#include "tools/ig/aar_hose_ig.h"
#include "tools/ig/ig_convert.hpp"

namespace {
namespace fdds = eprosima::fastdds::dds;
using aar::node::Participant;

/// A CSV file opened for writing; throws InputError when it cannot be created.
class CsvFile {
 public:
  CsvFile(const std::filesystem::path& path, const std::string& header)
      : file_(std::fopen(path.c_str(), "w")) {
    if (file_ == nullptr) throw aar::InputError(path.string() + ": cannot create this file");
    std::fprintf(file_, "%s\n", header.c_str());
  }
  ~CsvFile() {
    if (file_ != nullptr) std::fclose(file_);
  }
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  std::FILE* get() const { return file_; }

 private:
  std::FILE* file_;
};

std::string StateHeader() {
  std::string h =
      "frame,sim_time_s,status,model_revision,tanker_sequence,tanker_sim_time_s,"
      "tanker_source_time_ns,receiver_id,receiver_sequence,receiver_sim_time_s,step_done_time_ns,"
      "receive_time_ns,p_WH_x_m,p_WH_y_m,p_WH_z_m,q_WA_w,q_WA_x,q_WA_y,q_WA_z,p_WD_x_m,p_WD_y_m,"
      "p_WD_z_m,q_WD_w,q_WD_x,q_WD_y,q_WD_z,v_WD_x_mps,v_WD_y_mps,v_WD_z_mps,hose_length_m,"
      "tension_root_N,coupling,n_tangent,n_normal,n_binormal";
  for (const char* d : {"tangent", "normal", "binormal"}) {
    for (unsigned k = 0; k < aar::MAX_MODES; ++k) h += ",c_" + std::string(d) + std::to_string(k);
  }
  return h;
}

std::string HealthHeader() {
  std::string h =
      "receive_time_ns,node_id,sim_time_s,frames,period_mean_s,period_max_s,compute_p50_us,"
      "compute_p99_us,compute_max_us,wakeup_latency_p50_us,wakeup_latency_p99_us,"
      "wakeup_latency_max_us,overruns,skipped_slots,samples_accepted";
  for (unsigned r = 0; r < aar::REJECT_REASON_COUNT; ++r) h += ",rejected_" + std::to_string(r);
  h += ",tanker_input_age_s,status,hose_states_dropped,work_overruns,blocked_frames,"
       "commands_accepted,commands_rejected,last_command_sequence,last_command_result,"
       "second_writer_samples,host_restarts,fault_recoveries";
  return h;
}

std::string Health2Header() {
  std::string h = HealthHeader();
  h += ",n_receivers";
  for (unsigned r = 0; r < aar::MAX_RECEIVERS; ++r) h += ",receiver_id_" + std::to_string(r);
  for (unsigned r = 0; r < aar::MAX_RECEIVERS; ++r) {
    h += ",receiver_input_age_s_" + std::to_string(r);
  }
  h += ",contacts,captures,disconnects,breakaways,whip_warnings,missed_approaches,dropped_events,"
       "coupled_peak_tension_N";
  return h;
}

/// The columns NodeHealth and NodeHealth2 share (HealthHeader), without the line's end.
template <class Health>
void WriteHealthColumns(std::FILE* f, const Health& h) {
  std::fprintf(f, "%lld,%u,%.17g,%llu", static_cast<long long>(aar::node::WallClockNowNs()),
               h.node_id(), h.sim_time_s(), static_cast<unsigned long long>(h.frames()));
  for (double v : {h.period_mean_s(), h.period_max_s(), h.compute_p50_us(), h.compute_p99_us(),
                   h.compute_max_us(), h.wakeup_latency_p50_us(), h.wakeup_latency_p99_us(),
                   h.wakeup_latency_max_us()}) {
    std::fprintf(f, ",%.9g", v);
  }
  std::fprintf(f, ",%llu,%llu,%llu", static_cast<unsigned long long>(h.overruns()),
               static_cast<unsigned long long>(h.skipped_slots()),
               static_cast<unsigned long long>(h.samples_accepted()));
  for (auto r : h.rejected_by_reason()) {
    std::fprintf(f, ",%llu", static_cast<unsigned long long>(r));
  }
  std::fprintf(f, ",%.9g,%d,%llu,%llu,%llu,%llu,%llu", h.tanker_input_age_s(),
               static_cast<int>(h.status()),
               static_cast<unsigned long long>(h.hose_states_dropped()),
               static_cast<unsigned long long>(h.work_overruns()),
               static_cast<unsigned long long>(h.blocked_frames()),
               static_cast<unsigned long long>(h.commands_accepted()),
               static_cast<unsigned long long>(h.commands_rejected()));
  std::fprintf(f, ",%llu,%d,%llu,%llu,%llu",
               static_cast<unsigned long long>(h.last_command_sequence()),
               static_cast<int>(h.last_command_result()),
               static_cast<unsigned long long>(h.second_writer_samples()),
               static_cast<unsigned long long>(h.host_restarts()),
               static_cast<unsigned long long>(h.fault_recoveries()));
}

/// Everything the listeners write, behind one mutex (listeners run on Fast DDS threads).
class Recorder : public fdds::DataReaderListener {
 public:
  Recorder(const std::filesystem::path& out, int points)
      : points_(points),
        states_(out / "hose_state.csv", StateHeader()),
        events_(out / "events.csv",
                "sim_time_s,hose_id,event_sequence,kind,receiver_id,closure_speed_mps,p_WD_x_m,"
                "p_WD_y_m,p_WD_z_m,force_N"),
        health_(out / "health.csv", HealthHeader()),
        health2_(out / "health2.csv", Health2Header()),
        model_(std::make_unique<aar_ig::HoseDescription>()),
        model_sample_(std::make_unique<aar::HoseModel>()),
        buffer_(std::make_unique<double[][3]>(static_cast<std::size_t>(points > 0 ? points : 1))) {
    if (points_ > 0) {
      points_file_ =
          std::make_unique<CsvFile>(out / "hose_points.csv", "frame,sim_time_s,index,x_m,y_m,z_m");
    }
  }

  void Attach(fdds::DataReader* state, fdds::DataReader* model, fdds::DataReader* event,
              fdds::DataReader* health, fdds::DataReader* health2) {
    state_reader_ = state;
    model_reader_ = model;
    event_reader_ = event;
    health_reader_ = health;
    health2_reader_ = health2;
  }

  void on_data_available(fdds::DataReader* reader) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (reader == state_reader_) {
      while (reader->take_next_sample(&state_, &info_) == ReturnCode_t::RETCODE_OK) {
        if (info_.valid_data) WriteState();
      }
    } else if (reader == model_reader_) {
      while (reader->take_next_sample(model_sample_.get(), &info_) == ReturnCode_t::RETCODE_OK) {
        if (!info_.valid_data) continue;
        aar::tools::ToIgDescription(*model_sample_, *model_);
        have_model_ = true;
        ++models_;
      }
    } else if (reader == event_reader_) {
      while (reader->take_next_sample(&event_, &info_) == ReturnCode_t::RETCODE_OK) {
        if (!info_.valid_data) continue;
        std::fprintf(events_.get(), "%.17g,%u,%llu,%d,%u,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                     event_.sim_time_s(), event_.hose_id(),
                     static_cast<unsigned long long>(event_.event_sequence()),
                     static_cast<int>(event_.kind()), event_.receiver_id(),
                     event_.closure_speed_mps(), event_.p_WD_m().x(), event_.p_WD_m().y(),
                     event_.p_WD_m().z(), event_.force_N());
        ++n_events_;
      }
    } else if (reader == health_reader_) {
      while (reader->take_next_sample(&health_sample_, &info_) == ReturnCode_t::RETCODE_OK) {
        if (info_.valid_data) WriteHealth();
      }
    } else if (reader == health2_reader_) {
      while (reader->take_next_sample(&health2_sample_, &info_) == ReturnCode_t::RETCODE_OK) {
        if (info_.valid_data) WriteHealth2();
      }
    }
  }

  void Flush() {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::fflush(states_.get());
    std::fflush(events_.get());
    std::fflush(health_.get());
    std::fflush(health2_.get());
    if (points_file_) std::fflush(points_file_->get());
  }

  std::string Summary() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return std::to_string(n_states_) + " HoseState, " + std::to_string(n_events_) +
           " CouplingEvent, " + std::to_string(n_health_) + " NodeHealth, " +
           std::to_string(n_health2_) + " NodeHealth2, " + std::to_string(models_) +
           " HoseModel, " + std::to_string(n_points_) + " reconstructed hoses";
  }

 private:
  void WriteState() {
    const aar::HoseState& s = state_;
    std::FILE* f = states_.get();
    std::fprintf(f, "%llu,%.17g,%d,%u,%llu,%.17g,%lld,%u,%llu,%.17g,%lld,%lld",
                 static_cast<unsigned long long>(s.frame()), s.sim_time_s(),
                 static_cast<int>(s.status()), s.model_revision(),
                 static_cast<unsigned long long>(s.tanker_sequence()), s.tanker_sim_time_s(),
                 static_cast<long long>(s.tanker_source_time_ns()), s.receiver_id(),
                 static_cast<unsigned long long>(s.receiver_sequence()), s.receiver_sim_time_s(),
                 static_cast<long long>(s.step_done_time_ns()),
                 static_cast<long long>(aar::node::WallClockNowNs()));
    for (double v : {s.p_WH_m().x(), s.p_WH_m().y(), s.p_WH_m().z(), s.q_WA().w(), s.q_WA().x(),
                     s.q_WA().y(), s.q_WA().z(), s.p_WD_m().x(), s.p_WD_m().y(), s.p_WD_m().z(),
                     s.q_WD().w(), s.q_WD().x(), s.q_WD().y(), s.q_WD().z(), s.v_WD_mps().x(),
                     s.v_WD_mps().y(), s.v_WD_mps().z(), s.hose_length_m(), s.tension_root_N()}) {
      std::fprintf(f, ",%.17g", v);
    }
    std::fprintf(f, ",%d,%u,%u,%u", static_cast<int>(s.coupling()), s.n_tangent(), s.n_normal(),
                 s.n_binormal());
    for (const auto* c : {&s.c_tangent_m(), &s.c_normal_m(), &s.c_binormal_m()}) {
      for (double v : *c) std::fprintf(f, ",%.17g", v);
    }
    std::fprintf(f, "\n");
    ++n_states_;
    if (points_file_ && have_model_) {
      aar_ig::HoseCoefficients coefficients;
      aar::tools::ToIgCoefficients(s, coefficients);
      if (aar_ig::Reconstruct(*model_, coefficients, points_, buffer_.get())) {
        for (int i = 0; i < points_; ++i) {
          const double* p = buffer_[static_cast<std::size_t>(i)];
          std::fprintf(points_file_->get(), "%llu,%.17g,%d,%.17g,%.17g,%.17g\n",
                       static_cast<unsigned long long>(s.frame()), s.sim_time_s(), i, p[0], p[1],
                       p[2]);
        }
        ++n_points_;
      }
    }
  }

  void WriteHealth() {
    WriteHealthColumns(health_.get(), health_sample_);
    std::fprintf(health_.get(), "\n");
    std::fflush(health_.get());  // 1 Hz: written through, so that the file can be followed live
    ++n_health_;
  }

  void WriteHealth2() {
    const aar::NodeHealth2& h = health2_sample_;
    std::FILE* f = health2_.get();
    WriteHealthColumns(f, h);
    std::fprintf(f, ",%u", static_cast<unsigned>(h.n_receivers()));
    for (auto id : h.receiver_ids()) std::fprintf(f, ",%u", id);
    for (double age : h.receiver_input_age_s()) std::fprintf(f, ",%.9g", age);
    for (auto count : {h.contacts(), h.captures(), h.disconnects(), h.breakaways(),
                       h.whip_warnings(), h.missed_approaches(), h.dropped_events()}) {
      std::fprintf(f, ",%llu", static_cast<unsigned long long>(count));
    }
    std::fprintf(f, ",%.17g\n", h.coupled_peak_tension_N());
    ++n_health2_;
  }

  std::mutex mutex_;
  int points_;
  CsvFile states_;
  CsvFile events_;
  CsvFile health_;
  CsvFile health2_;
  std::unique_ptr<CsvFile> points_file_;
  std::unique_ptr<aar_ig::HoseDescription> model_;
  std::unique_ptr<aar::HoseModel> model_sample_;
  bool have_model_ = false;
  std::unique_ptr<double[][3]> buffer_;  // rebuilt points (points_) [m]
  fdds::DataReader* state_reader_ = nullptr;
  fdds::DataReader* model_reader_ = nullptr;
  fdds::DataReader* event_reader_ = nullptr;
  fdds::DataReader* health_reader_ = nullptr;
  fdds::DataReader* health2_reader_ = nullptr;
  aar::HoseState state_;
  aar::CouplingEvent event_;
  aar::NodeHealth health_sample_;
  aar::NodeHealth2 health2_sample_;
  fdds::SampleInfo info_;
  std::uint64_t n_states_ = 0;
  std::uint64_t n_events_ = 0;
  std::uint64_t n_health_ = 0;
  std::uint64_t n_health2_ = 0;
  std::uint64_t models_ = 0;
  std::uint64_t n_points_ = 0;
};

}  // namespace

namespace {

int Main(int argc, char** argv) {
  const std::atomic<bool>& stop = aar::node::InstallStopSignals();
  CLI::App app{"aar_recorder: records aar_node's output topics as CSV", "aar_recorder"};
  std::string out;
  app.add_option("--out", out, "folder for the CSV files (created)")->required()->type_name("DIR");
  double duration_s = 0.0;
  app.add_option("--duration", duration_s, "stop after this many seconds (0 = until a signal)")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::NonNegativeNumber)
      ->type_name("S");
  int points = 0;
  app.add_option("--points", points, "also rebuild the hose at N points per HoseState")
      ->check(CLI::Range(0, 100000))
      ->type_name("N");
  int domain = 0;
  CLI::Option* domain_option = app.add_option("--domain", domain, "DDS domain id")
                                   ->check(CLI::Range(0, 232))
                                   ->type_name("ID");
  std::string qos;
  CLI::Option* qos_option =
      app.add_option("--qos-profile", qos, "Fast DDS XML profile file (default: loopback only)")
          ->type_name("FILE");
  aar::cli::ConfigOptions config_options;
  app.add_option("--config", config_options.path,
                 "take the domain, the QoS profile and the DDS-Security of this configuration's "
                 "node section (--domain and --qos-profile win)")
      ->type_name("FILE");
  app.add_option("--set", config_options.sets, "override a key of --config (repeatable)")
      ->type_name("KEY=VALUE");
  app.footer("Exit codes: 0 ok (also after SIGINT/SIGTERM), 2 bad input.");
  if (const int code = aar::cli::Parse(app, argc, argv); code >= 0) return code;
  if (points == 1) {
    std::fprintf(stderr, "aar_recorder: --points 1: need at least 2 points (or 0)\n");
    return aar::kExitBadInput;
  }

  return aar::RunGuarded("aar_recorder", [&] {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw aar::InputError(out + ": cannot create this folder: " + ec.message());
    aar::SecurityConfig security;
    if (!config_options.path.empty()) {
      const aar::Config config = aar::cli::Load(config_options);
      if (domain_option->count() == 0) domain = config.node.domain_id;
      if (qos_option->count() == 0) qos = config.node.qos_profile;
      security = config.node.security;
    } else if (!config_options.sets.empty()) {
      throw aar::InputError("--set: needs --config");
    }
    // the recorder reads like an image generator
    Participant participant(qos, domain,
                            aar::node::SecurityFilesFor(security, aar::node::kIdentityIg));
    Recorder recorder(out, points);
    auto reader = [&](const char* topic, fdds::TypeSupport type, const char* profile) {
      return participant.CreateReader(participant.GetTopic(topic, std::move(type)), profile);
    };
    fdds::DataReader* model =
        reader(aar::node::kTopicHoseModel, fdds::TypeSupport(new aar::HoseModelPubSubType),
               "hose_model_reader");
    fdds::DataReader* state =
        reader(aar::node::kTopicHoseState, fdds::TypeSupport(new aar::HoseStatePubSubType),
               "hose_state_log_reader");  // a logger: every frame, not only the latest
    fdds::DataReader* event =
        reader(aar::node::kTopicCouplingEvent, fdds::TypeSupport(new aar::CouplingEventPubSubType),
               "coupling_event_reader");
    fdds::DataReader* health =
        reader(aar::node::kTopicNodeHealth, fdds::TypeSupport(new aar::NodeHealthPubSubType),
               "node_health_reader");
    fdds::DataReader* health2 =
        reader(aar::node::kTopicNodeHealth2, fdds::TypeSupport(new aar::NodeHealth2PubSubType),
               "node_health_reader");
    recorder.Attach(state, model, event, health, health2);
    for (fdds::DataReader* r : {model, state, event, health, health2}) r->set_listener(&recorder);
    const auto start = std::chrono::steady_clock::now();
    while (!stop.load() && (duration_s <= 0.0 || std::chrono::steady_clock::now() - start <
                                                     std::chrono::duration<double>(duration_s))) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    for (fdds::DataReader* r : {model, state, event, health, health2}) r->set_listener(nullptr);
    recorder.Flush();
    std::fprintf(stderr, "aar_recorder: %s in %s\n", recorder.Summary().c_str(), out.c_str());
    return static_cast<int>(aar::kExitOk);
  });
}

}  // namespace

int main(int argc, char** argv) { return aar::RunProgramMain("aar_recorder", Main, argc, argv); }
