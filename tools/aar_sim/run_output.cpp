#include "tools/aar_sim/run_output.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "core/app/gnuplot.hpp"
#include "core/common/errors.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/reference_simulator.hpp"
#include "core/sim/relinearising_simulator.hpp"
#include "core/sim/scenario_run.hpp"

namespace aar::sim {
namespace {

/// FNV-1a over the bytes of a sequence of doubles: a fingerprint of a final state.
std::uint64_t Fingerprint(const double* values, std::size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto* bytes = reinterpret_cast<const unsigned char*>(values);
  for (std::size_t i = 0; i < n * sizeof(double); ++i) {
    h ^= bytes[i];
    h *= 1099511628211ULL;
  }
  return h;
}

/// The paper's Fig. 12 layout: basket lateral motion on top, the receiver's probe relative to
/// the basket's steady position below (left out when no receiver flew). The folder and the
/// title reach gnuplot as ARG1..ARG3, the number of panels as ARG4.
void WritePlot(const std::string& dir, const std::string& title, bool receiver) {
  static const char* const kScript =
      "panels = int(ARG4)\n"
      "set terminal pngcairo size 1000,(400 * panels) font 'sans,10'\nset output ARG1\n"
      "set datafile separator ','\nset key autotitle columnhead\nset grid\n"
      "set multiplot layout panels,1 title ARG3 noenhanced\n"
      "set title 'basket (coupling point) lateral displacement'\n"
      "set xlabel 'time [s]'\nset ylabel 'lateral [m]'\n"
      "plot ARG2 using 1:4 with lines lw 2 lc rgb '#1f4e9c' title 'basket lateral'\n"
      "if (panels > 1) {\n"
      "  set title 'receiver probe tip relative to the basket'\n"
      "  set ylabel 'distance [m]'\n"
      "  plot ARG2 using 1:($15 - $3) with lines lw 2 lc rgb '#c0392b' title "
      "'probe trail - basket trail', "
      "ARG2 using 1:($16 - $4) with lines lw 2 lc rgb '#27ae60' title "
      "'probe lateral - basket lateral'\n"
      "}\n"
      "unset multiplot\nset output\n";
  cli::RunGnuplot(kScript, {{"--out", dir + "/fig12.png"},
                            {"--out", dir + "/history.csv"},
                            {"scenario description", title},
                            {"panels", receiver ? "2" : "1"}});
}

/// The docking picture of a run with a receiver (docking.png): the basket's coupling point and the
/// probe tip in three views (side: trail-drop, top: trail-lateral, from behind: lateral-drop), the
/// push-in (the probe's trail from the exit), the reel's travel (the length taken in) and the root
/// tension against time, every docking event of events.csv a labelled vertical line in the last
/// three. The files and the title reach gnuplot as ARG1..ARG4, the number of events as ARG5.
void WriteDockingPlot(const std::string& dir, const std::string& title, std::int64_t events) {
  static const char* const kScript =
      "set terminal pngcairo size 1500,900 font 'sans,10'\nset output ARG1\n"
      "set datafile separator ','\nset grid\nset key autotitle columnhead\n"
      "set multiplot layout 2,3 title ARG4 noenhanced\n"
      "basket = \"lw 2 lc rgb '#1f4e9c' title 'basket (coupling point)'\"\n"
      "probe = \"lw 1 dt 2 lc rgb '#c0392b' title 'probe tip'\"\n"
      "set title 'side view'\nset xlabel 'trail [m]'\nset ylabel 'drop [m]'\nset yrange [*:*] "
      "reverse\n"
      "plot ARG2 using 3:5 with lines @basket, ARG2 using 15:17 with lines @probe\n"
      "set title 'top view'\nset xlabel 'trail [m]'\nset ylabel 'lateral [m]'\nset yrange [*:*] "
      "noreverse\n"
      "plot ARG2 using 3:4 with lines @basket, ARG2 using 15:16 with lines @probe\n"
      "set title 'from behind'\nset xlabel 'lateral [m]'\nset ylabel 'drop [m]'\nset yrange [*:*] "
      "reverse\n"
      "plot ARG2 using 4:5 with lines @basket, ARG2 using 16:17 with lines @probe\n"
      "set yrange [*:*] noreverse\nset xlabel 'time [s]'\n"
      "events = int(ARG5) > 0\n"
      "stats ARG2 using 21 nooutput\nL0 = STATS_max\n"
      "do for [panel = 1:3] {\n"
      "  if (panel == 1) { set title 'push-in: probe trail from the exit'; set ylabel 'trail [m]'; "
      "c = 15 }\n"
      "  if (panel == 2) { set title 'reel travel: hose taken in'; set ylabel 'taken in [m]'; c = "
      "21 }\n"
      "  if (panel == 3) { set title 'root tension'; set ylabel 'tension [N]'; c = 12 }\n"
      "  set yrange [*:*]\n"
      "  stats ARG2 using (panel == 2 ? L0 - column(c) : column(c)) nooutput\n"
      "  lo = STATS_min; hi = STATS_max; if (hi <= lo) { hi = lo + 1 }\n"
      "  set yrange [lo - 0.05 * (hi - lo):hi + 0.15 * (hi - lo)]\n"
      "  if (events) {\n"
      "    plot ARG2 using 1:(panel == 2 ? L0 - column(c) : column(c)) with lines lw 2 lc rgb "
      "'#1f4e9c' notitle, \\\n"
      "         ARG3 using 1:(lo - 0.05 * (hi - lo)):(0):(1.1 * (hi - lo)) with vectors nohead lc "
      "rgb '#888888' notitle, \\\n"
      "         ARG3 using 1:(hi + 0.05 * (hi - lo)):2 with labels rotate left font ',8' notitle\n"
      "  } else {\n"
      "    plot ARG2 using 1:(panel == 2 ? L0 - column(c) : column(c)) with lines lw 2 lc rgb "
      "'#1f4e9c' notitle\n"
      "  }\n"
      "}\n"
      "unset multiplot\nset output\n";
  cli::RunGnuplot(kScript, {{"--out", dir + "/docking.png"},
                            {"--out", dir + "/history.csv"},
                            {"--out", dir + "/events.csv"},
                            {"scenario description", title},
                            {"events", std::to_string(events)}});
}

/// The header of coefficients.csv: time, every c_k, every rate (names by direction t, n, b).
void WriteCoefficientHeader(std::ostream& out, const SimOutputs& first) {
  out << "time_s";
  const char* dirs[3] = {"t", "n", "b"};
  for (int d = 0; d < 3; ++d) {
    for (int k = 0; k < first.coefficients[static_cast<std::size_t>(d)].n; ++k) {
      out << ",c_" << dirs[d] << k + 1 << "_m";
    }
  }
  for (int d = 0; d < 3; ++d) {
    for (int k = 0; k < first.coefficients[static_cast<std::size_t>(d)].n; ++k) {
      out << ",c_dot_" << dirs[d] << k + 1 << "_mps";
    }
  }
  out << "\n";
}

/// A line of a CSV file built in memory and written at once: numbers by std::to_chars in the
/// text a stream of the same precision writes (%.{precision}g), without the stream's locale
/// machinery per number, which costs more than a held step per row of coefficients.
class CsvLine {
 public:
  /// Numbers with `precision` significant digits [-].
  explicit CsvLine(int precision) : precision_(precision) {}
  /// Appends `v` as %.{precision}g.
  CsvLine& operator<<(double v) {
    char buffer[64];
    const std::to_chars_result r =
        std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, precision_);
    text_.append(buffer, r.ptr);
    return *this;
  }
  /// Appends an integer in decimal.
  template <class I>
  requires std::is_integral_v<I> CsvLine& operator<<(I v) {
    char buffer[32];
    const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, v);
    text_.append(buffer, r.ptr);
    return *this;
  }
  /// Appends one character.
  CsvLine& operator<<(char c) {
    text_.push_back(c);
    return *this;
  }
  /// Appends a string.
  CsvLine& operator<<(const char* text) {
    text_.append(text);
    return *this;
  }
  /// Writes the line to `out` and starts the next one.
  void WriteTo(std::ostream& out) {
    out.write(text_.data(), static_cast<std::streamsize>(text_.size()));
    text_.clear();
  }

 private:
  int precision_;
  std::string text_;
};

/// One row of coefficients.csv into `line`.
void WriteCoefficientRow(CsvLine& line, const SimOutputs& o) {
  line << o.sim_time_s;
  for (const auto& c : o.coefficients) {
    for (int j = 0; j < c.n; ++j) line << ',' << c.c[static_cast<std::size_t>(j)];
  }
  for (const auto& c : o.coefficients) {
    for (int j = 0; j < c.n; ++j) line << ',' << c.c_dot[static_cast<std::size_t>(j)];
  }
  line << '\n';
}

/// The probe tip relative to the hose exit in A, as (trail, lateral, drop) [m]; NaN without a
/// receiver.
Vec3 ProbeTrailLateralDrop(const SimInputs& in, const SimOutputs& o,
                           const ScenarioGeometry& geometry) {
  if (!in.receiver_present) return Vec3::Constant(std::nan(""));
  const Vec3 tip_W = in.receiver.p_WB + in.receiver.q_WB * geometry.ProbeTipOf(in.receiver_id);
  const Vec3 exit_W = in.tanker.p_WB + in.tanker.q_WB * geometry.exit_T;
  return TrailLateralDrop(o.q_WA.conjugate() * (tip_W - exit_W));
}

}  // namespace

std::string FinalStateHash(const HoseSimulator& sim) {
  std::vector<double> final_y;
  const auto* relinearising = dynamic_cast<const RelinearisingSimulator*>(&sim);
  const HoseSimulator* running = relinearising ? &relinearising->active() : &sim;
  if (const auto* modal = dynamic_cast<const ModalSimulator*>(running)) {
    const ModalStateVector& y = modal->state().y;
    final_y.assign(y.data(), y.data() + y.size());
  } else if (const auto* reference = dynamic_cast<const ReferenceSimulator*>(running)) {
    final_y = reference->state();
  }
  char hash[32];
  std::snprintf(hash, sizeof(hash), "%016llx",
                static_cast<unsigned long long>(Fingerprint(final_y.data(), final_y.size())));
  return hash;
}

nlohmann::json RunAndWrite(HoseSimulator& sim, const Scenario& scenario, const Config& config,
                           const RunWriteOptions& options) {
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config);
  if (options.plot) {
    cli::RefuseControlCharacters("--out", options.out);
    cli::RefuseControlCharacters(scenario.source + ": description", scenario.description);
  }
  std::error_code ec;
  std::filesystem::create_directories(options.out, ec);
  if (ec) throw InputError(options.out + ": cannot create the folder: " + ec.message());
  std::ofstream history(options.out + "/history.csv");
  std::ofstream coefficients(options.out + "/coefficients.csv");
  std::ofstream events(options.out + "/events.csv");
  if (!history || !coefficients || !events) {
    throw InputError(options.out + ": cannot write the time histories");
  }
  const SimOutputs& first = sim.outputs();
  const Vec3 steady_tld = TrailLateralDrop(first.p_AD);
  CsvLine history_line(10);
  CsvLine coefficient_line(12);
  history << "time_s,frame,trail_m,lateral_m,drop_m,p_WD_north_m,p_WD_east_m,"
             "p_WD_down_m,v_WD_north_mps,v_WD_east_mps,v_WD_down_mps,"
             "tension_root_N,status,receiver,probe_trail_m,probe_lateral_m,"
             "probe_drop_m,coupling,slack_predicted,least_tension_N,hose_length_m\n";
  events.precision(10);
  events << "time_s,kind,receiver,closure_speed_mps,force_N,location,impulse_Ns,offset_m,"
            "whip_risk,p_trail_m,p_lateral_m,p_drop_m\n";
  std::array<std::int64_t, 5> event_counts{};
  WriteCoefficientHeader(coefficients, first);
  double lateral_min = steady_tld.y(), lateral_max = steady_tld.y();
  double tension_max = first.tension_root_N;
  double coupled_peak_tension = 0.0;  // the models' own peak since a capture, over the run
  std::int64_t first_rejected = -1;   // frame of the first rejected step
  bool any_receiver = false;          // a receiver flew in some frame
  SimStatus first_status = SimStatus::kOk;
  std::int64_t slack_frames = 0;                 // rows with slack_predicted
  double first_slack_s = -1.0;                   // the first of them [s]
  double least_tension = first.least_tension_N;  // over the run [N]
  double length_min = first.hose_length_m;       // deployed length over the run [m]
  const auto summary = RunScenario(
      sim, scenario, geometry, [&](std::int64_t k, const SimInputs& in, const SimOutputs& o) {
        any_receiver = any_receiver || in.receiver_present;
        const Vec3 tld = TrailLateralDrop(o.p_AD);
        const Vec3 probe_tld = ProbeTrailLateralDrop(in, o, geometry);
        lateral_min = std::min(lateral_min, tld.y());
        lateral_max = std::max(lateral_max, tld.y());
        tension_max = std::max(tension_max, o.tension_root_N);
        coupled_peak_tension = std::max(coupled_peak_tension, o.coupled_peak_tension_N);
        history_line << o.sim_time_s << ',' << o.frame << ',' << tld.x() << ',' << tld.y() << ','
                     << tld.z() << ',' << o.p_WD.x() << ',' << o.p_WD.y() << ',' << o.p_WD.z()
                     << ',' << o.v_WD.x() << ',' << o.v_WD.y() << ',' << o.v_WD.z() << ','
                     << o.tension_root_N << ',' << SimStatusName(o.status) << ','
                     << (in.receiver_present ? 1 : 0) << ',' << probe_tld.x() << ','
                     << probe_tld.y() << ',' << probe_tld.z() << ',' << static_cast<int>(o.coupling)
                     << ',' << (o.slack_predicted ? 1 : 0) << ',' << o.least_tension_N << ','
                     << o.hose_length_m << '\n';
        history_line.WriteTo(history);
        least_tension = std::min(least_tension, o.least_tension_N);
        length_min = std::min(length_min, o.hose_length_m);
        if (o.slack_predicted) {
          if (slack_frames == 0) first_slack_s = o.sim_time_s;
          ++slack_frames;
        }
        for (int i = 0; i < o.coupling_events.count; ++i) {
          const DockingEvent& e = o.coupling_events.events[static_cast<std::size_t>(i)];
          ++event_counts[static_cast<std::size_t>(e.kind)];
          const Vec3 p = TrailLateralDrop(e.p_A);
          events << e.time_s << ',' << DockingEventKindName(e.kind) << ',' << e.receiver_id << ','
                 << e.closure_speed_mps << ',' << e.force_N << ',' << BasketFeatureName(e.location)
                 << ',' << e.impulse_Ns << ',' << e.offset_m << ',' << (e.whip_risk ? 1 : 0) << ','
                 << p.x() << ',' << p.y() << ',' << p.z() << '\n';
        }
        WriteCoefficientRow(coefficient_line, o);
        coefficient_line.WriteTo(coefficients);
        if (options.on_frame) options.on_frame(k + 1, o.sim_time_s);
        if (o.status != SimStatus::kOk && first_rejected < 0) {
          first_rejected = k;
          first_status = o.status;
        }
      });
  history.close();
  coefficients.close();
  events.close();
  const auto* relinearising = dynamic_cast<const RelinearisingSimulator*>(&sim);
  // a rejected step ends the valid part of the run: the summary says so, and only that
  const bool complete = first_rejected < 0;
  const double simulated =
      static_cast<double>(complete ? summary.frames : first_rejected) * sim.dt();
  nlohmann::json j;
  j["scenario"] = scenario.source;
  j["description"] = scenario.description;
  j["sets"] = options.sets;
  j["model"] = sim.name();
  j["frames"] = summary.frames;
  j["rejected_steps"] = summary.rejected;
  j["complete"] = complete;
  j["simulated_s"] = simulated;
  if (!complete) {
    j["first_rejected_step_s"] = static_cast<double>(first_rejected) * sim.dt();
    j["first_rejected_status"] = SimStatusName(first_status);
  }
  j["step_cpu_s"] = summary.cpu_seconds;
  j["real_time_factor"] = summary.cpu_seconds > 0.0 ? simulated / summary.cpu_seconds : 0.0;
  j["us_per_step"] = 1e6 * summary.cpu_seconds / std::max(1.0, static_cast<double>(summary.frames));
  j["steady_trail_m"] = steady_tld.x();
  j["steady_drop_m"] = steady_tld.z();
  j["basket_lateral_min_m"] = lateral_min;
  j["basket_lateral_max_m"] = lateral_max;
  j["basket_lateral_peak_to_peak_m"] = lateral_max - lateral_min;
  j["tension_root_max_N"] = tension_max;
  j["coupled_peak_tension_N"] = coupled_peak_tension;
  j["relinearisations"] = relinearising ? relinearising->relinearisations() : 0;
  j["slack_predicted_frames"] = slack_frames;
  j["least_tension_N"] = least_tension;
  j["hose_length_min_m"] = length_min;
  j["hose_length_final_m"] = sim.outputs().hose_length_m;
  if (slack_frames > 0) j["first_slack_predicted_s"] = first_slack_s;
  j["model_revision"] = sim.outputs().model_revision;
  j["final_state_hash"] = FinalStateHash(sim);
  nlohmann::json counts;
  for (int k = 0; k < static_cast<int>(event_counts.size()); ++k) {
    counts[DockingEventKindName(static_cast<DockingEventKind>(k))] =
        event_counts[static_cast<std::size_t>(k)];
  }
  j["events"] = counts;
  j["missed_approaches"] = sim.outputs().docking.missed_approaches;
  std::ofstream(options.out + "/summary.json") << j.dump(2) << "\n";
  if (options.plot) {
    WritePlot(options.out, scenario.description, any_receiver);
    if (any_receiver) {
      std::int64_t all_events = 0;
      for (const std::int64_t c : event_counts) all_events += c;
      events.flush();
      history.flush();
      WriteDockingPlot(options.out, scenario.description, all_events);
    }
  }
  return j;
}

}  // namespace aar::sim
