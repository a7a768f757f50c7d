// `swarm`: the command line. Parses flags, builds the scenario, hands it to the engine.
#include <signal.h>
#include <sys/wait.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <thread>

#include "core/faults.hpp"
#include "core/layout.hpp"
#include "core/scenario.hpp"
#include "orchestrator/batch.hpp"
#include "orchestrator/compose.hpp"
#include "orchestrator/evolve.hpp"
#include "orchestrator/experiment.hpp"
#include "orchestrator/harvest.hpp"
#include "orchestrator/interop.hpp"
#include "orchestrator/launch.hpp"
#include "orchestrator/report.hpp"
#include "orchestrator/supervisor.hpp"
#include "orchestrator/view_run.hpp"
#include "orchestrator/view_server.hpp"
#include "transport/dds/config.hpp"
#include "transport/dds/process_log.hpp"
#include "world/placement.hpp"
#include "world/world.hpp"

namespace fs = std::filesystem;
using namespace swarm;

namespace {

constexpr int kExitInvalid = 2;    // bad flags or scenario: nothing ran
constexpr int kExitLost = 5;       // the history checker found resources lost or counted twice
constexpr int kExitWorldDied = 6;  // the world was killed: the JSON holds the history up to then

// CLI11's own checks let "-1" wrap into an unsigned flag and print ranges of 300 digits: these
// take exactly what the flag means and say so.
CLI::Validator whole(std::uint64_t min,
                     std::uint64_t max = std::numeric_limits<std::uint64_t>::max()) {
  const std::string range =
      "a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        std::uint64_t x = 0;
        const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        if (v.empty() || ec != std::errc() || end != v.data() + v.size() || x < min || x > max)
          return "must be " + range + ", not '" + v + "'";
        return "";
      },
      min == 0 ? "UINT" : "UINT>=" + std::to_string(min));
}

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !std::isfinite(x) || x <= 0)
          return "must be a number above 0, not '" + v + "'";
        return "";
      },
      "NUMBER>0");
}

struct RunFlags {
  std::string scenario_path;
  Overrides overrides;
  unsigned threads = 1;
  bool json = false;
  std::string out_dir;
  bool quiet = false;
  std::vector<std::string> faults;  // --fault ACTION[:PARAMS]:TARGET@SECONDS
  int view_port = -1;               // --view PORT: the live view (-1: none)
  orchestrator::ViewOptions view;
  double speed = 1;        // swarm run --view: times real time
  double view_linger = 0;  // seconds the view stays up after the run (-1: until Ctrl-C)
};

void add_view_flags(CLI::App* cmd, RunFlags& f) {
  cmd->add_option("--view", f.view_port,
                  "serve the live view on this port (http://127.0.0.1:PORT/; 0: any free port)")
      ->check(whole(0, 65535));
  cmd->add_option("--view-host", f.view.host, "address the view listens on")->capture_default_str();
  cmd->add_option("--view-linger", f.view_linger,
                  "seconds the view stays up after the run (-1: until Ctrl-C)")
      ->capture_default_str();
}

// Keeps the view up after the run as --view-linger says.
void linger(const RunFlags& f, orchestrator::ViewServer& view) {
  if (f.view_linger == 0) return;
  std::cerr << "the run is over; the view stays at " << view.url()
            << (f.view_linger < 0 ? " until Ctrl-C\n" : "\n");
  if (f.view_linger < 0) return view.wait();
  std::this_thread::sleep_for(std::chrono::duration<double>(f.view_linger));
}

std::unique_ptr<orchestrator::ViewServer> open_view(const RunFlags& f) {
  if (f.view_port < 0) return nullptr;
  auto o = f.view;
  o.port = f.view_port;
  auto view = std::make_unique<orchestrator::ViewServer>(o);
  std::cerr << "the live view: " << view->url() << "\n";
  return view;
}

void add_override_flags(CLI::App* cmd, RunFlags& f) {
  cmd->add_option("SCENARIO", f.scenario_path, "scenario file (YAML)")->required();
  cmd->add_option("--seed", f.overrides.seed, "seed of the first replicate")->check(whole(0));
  cmd->add_option("--replicates", f.overrides.replicates, "number of runs, seeds SEED, SEED+1, ...")
      ->check(whole(1, std::numeric_limits<std::uint32_t>::max()));
  cmd->add_option("--algorithm", f.overrides.algorithm,
                  "cpfa | mpfa_static | mpfa_dynamic | mpfa_global_static | mpfa_global_dynamic | "
                  "mpfa_central | mpfa_explosion | mpfa_t | ddsa (docs/algorithms.md)");
  cmd->add_option("--distribution", f.overrides.distribution,
                  "random | partially_clustered | clustered | edges | corners");
  cmd->add_option("--robots", f.overrides.robots, "number of searching robots")
      ->check(whole(1, std::numeric_limits<std::uint32_t>::max()));
  cmd->add_option("--depots", f.overrides.depots, "number of depots (collection zones)")
      ->check(whole(0, std::numeric_limits<std::uint32_t>::max()));
  cmd->add_option("--duration", f.overrides.duration_s, "simulated seconds (upper bound)")
      ->check(positive());
  cmd->add_flag(
      "--ideal-transport", f.overrides.ideal_transport,
      "mpfa_explosion / mpfa_t: delivery depots pass through everything (MPFA*, MPFA_T*)");
  cmd->add_flag(
      "--traffic-rules", f.overrides.traffic_rules,
      "mpfa_explosion / mpfa_t: solid delivery depots start on their lanes and queue behind "
      "a body ahead (transport.traffic_rules)");
}

void add_fault_flag(CLI::App* cmd, RunFlags& f) {
  cmd->add_option(
      "--fault", f.faults,
      "ACTION:TARGET@SECONDS (simulated), repeatable: kill|stop|cont|restart of depot-N, "
      "robot-N or world; with --netns also netem:loss=10%,delay=50ms:all@0, "
      "partition:depot-2@40, heal:all@60 (docs/faults.md)");
}

Scenario load(const RunFlags& f) {
  Scenario s = load_scenario_file(f.scenario_path);
  apply_overrides(s, f.overrides);
  for (const auto& flag : f.faults) *s.add_faults() = parse_fault_flag(flag);
  if (s.name() == "unnamed") s.set_name(fs::path(f.scenario_path).stem().string());
  check(s);
  return s;
}

std::string run_dir_name(const Scenario& s) {
  return s.name() + "-" + algorithm_name(s.algorithm()) + "-" +
         distribution_name(s.resources().distribution()) + "-s" + std::to_string(s.seed());
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  if (!out) throw std::runtime_error("cannot write " + p.string());
  out << text;
}

// swarm run --view: the first replicate, paced, drawn live.
int cmd_run_view(const RunFlags& f, const Scenario& s) {
  auto view = open_view(f);
  orchestrator::RunOptions o;
  o.keep_event_lines = true;
  const auto r = orchestrator::run_in_view(orchestrator::replicate(s).front(), o, *view, f.speed);
  const auto j = orchestrator::summary_json(r);
  if (f.json)
    std::cout << j.dump() << "\n" << std::flush;
  else
    std::printf("seed %llu  collected %u  sha256 %s\n",
                static_cast<unsigned long long>(r.scenario.seed()), r.collected(),
                r.metrics.event_log_sha256.c_str());
  linger(f, *view);
  return r.check && !r.check->ok() ? kExitLost : 0;
}

int cmd_run(const RunFlags& f) {
  const Scenario s = load(f);
  if (f.view_port >= 0) return cmd_run_view(f, s);
  const auto runs = orchestrator::replicate(s);
  orchestrator::BatchOptions bo;
  bo.threads = std::max(1u, f.threads);
  bo.progress_bar = !f.quiet;
  const bool write_out = !f.out_dir.empty();
  bo.run.keep_event_lines = write_out;
  bo.run.record_trails = write_out;
  bo.run.record_frames = write_out;
  std::ofstream runs_csv, runs_jsonl;
  if (write_out) {
    fs::create_directories(f.out_dir);
    write_file(fs::path(f.out_dir) / "scenario.yaml", to_yaml(with_effective_parameters(s)));
    runs_csv.open(fs::path(f.out_dir) / "runs.csv");
    runs_jsonl.open(fs::path(f.out_dir) / "runs.jsonl");
    runs_csv << orchestrator::csv_header();
  }
  std::vector<double> times;
  std::vector<double> collected;
  std::size_t unsound = 0;  // runs whose history shows a resource lost or counted twice
  if (!f.json) {
    std::printf("%-6s %-12s %9s %10s %9s %9s %9s %9s\n", "seed", "algorithm", "collected",
                "t_frac_s", "search_s", "travel_s", "collide_s", "wall_s");
  }
  orchestrator::run_batch(runs, bo, [&](std::size_t, orchestrator::RunResult& r) {
    const auto j = orchestrator::summary_json(r);
    if (f.json) {
      std::cout << j.dump() << "\n" << std::flush;
    } else {
      const auto& m = r.metrics;
      std::printf("%-6llu %-12s %9u %10s %9.0f %9.0f %9.0f %9.2f\n",
                  static_cast<unsigned long long>(r.scenario.seed()),
                  algorithm_name(r.scenario.algorithm()).c_str(), r.collected(),
                  m.time_to_fraction_s ? std::to_string(*m.time_to_fraction_s).c_str() : "-",
                  m.search_s(), m.travel_s(), m.collision_s(), r.wall_s);
      std::fflush(stdout);
    }
    if (r.check && !r.check->ok()) {
      ++unsound;
      std::fprintf(stderr, "swarm run: seed %llu: the history checker failed: %s\n",
                   static_cast<unsigned long long>(r.scenario.seed()),
                   orchestrator::to_json(*r.check).dump().c_str());
    }
    if (r.metrics.time_to_fraction_s) times.push_back(*r.metrics.time_to_fraction_s);
    collected.push_back(r.collected());
    if (write_out) {
      const fs::path dir = fs::path(f.out_dir) / run_dir_name(r.scenario);
      fs::create_directories(dir);
      std::string log;
      for (const auto& line : r.event_lines) log += line + "\n";
      write_file(dir / "events.log", log);
      write_file(dir / "per_minute.csv", orchestrator::per_minute_csv(r));
      write_file(dir / "arena.svg", orchestrator::arena_svg(r));
      write_file(dir / "frames.jsonl", r.frames);
      write_file(dir / "summary.json", j.dump(2) + "\n");
      runs_csv << orchestrator::csv_row(r);
      runs_jsonl << j.dump() << "\n";
    }
  });
  if (!f.json && runs.size() > 1) {
    auto median = [](std::vector<double> v) {
      if (v.empty()) return std::nan("");
      std::sort(v.begin(), v.end());
      const std::size_t k = v.size() / 2;
      return v.size() % 2 ? v[k] : (v[k - 1] + v[k]) / 2;
    };
    std::printf(
        "median collected %.1f; median time to %.0f%% %.1f s (%zu of %zu runs reached it)\n",
        median(collected), 100 * s.metrics().fraction(), median(times), times.size(), runs.size());
  }
  return unsound ? kExitLost : 0;
}

struct LaunchFlags {
  RunFlags run;
  orchestrator::LaunchOptions options;
  bool netns = false;  // --netns: 3 hosts unless --netns-hosts says otherwise
  transport::dds::Vendor rogue_vendor = transport::dds::Vendor::kCyclone;
  CLI::Option* rogue = nullptr;
};

int cmd_launch(const LaunchFlags& f) {
  const Scenario s = load(f.run);
  signal(SIGINT, [](int) { orchestrator::request_launch_stop(); });
  signal(SIGTERM, [](int) { orchestrator::request_launch_stop(); });
  const auto runs = orchestrator::replicate(s);
  int failures = 0, unsound = 0, world_deaths = 0;
  auto view = open_view(f.run);
  for (const auto& r : runs) {
    nlohmann::json j;
    try {
      orchestrator::LaunchOptions o = f.options;
      if (view) {
        o.on_frame = [v = view.get()](const std::string& line) { v->publish(line); };
        o.on_processes = [v = view.get()](nlohmann::json rows) {
          v->set_processes(std::move(rows));
        };
      }
      if (!f.run.out_dir.empty()) {
        fs::create_directories(f.run.out_dir);
        o.history_path =
            (fs::path(f.run.out_dir) / ("history-s" + std::to_string(r.seed()) + ".log")).string();
      }
      j = orchestrator::launch(r, o);
      if (view) view->finish(j);
    } catch (const ScenarioError&) {
      throw;  // bad flags or scenario: exit 2, nothing ran
    } catch (const std::exception& e) {
      std::cerr << "swarm launch: seed " << r.seed() << ": " << e.what() << "\n";
      ++failures;
      if (!f.run.out_dir.empty() || runs.size() == 1) return 1;
      continue;
    }
    if (f.run.json) {
      std::cout << j.dump() << "\n" << std::flush;
    } else {
      std::printf(
          "seed %llu  %s %s  %zu processes  collected %d  %.0f ticks/s  discovery %.2f s  "
          "overruns %llu  late %llu  sha256 %s\n",
          static_cast<unsigned long long>(r.seed()),
          orchestrator::vendor_mix_name(f.options.vendor),
          transport::dds::mode_name(f.options.mode), j.value("processes", std::size_t{0}),
          j.value("collected", 0), j.value("ticks_per_s", 0.0), j.value("discovery_s", 0.0),
          j.value("world_overruns", 0ull), j.value("late_commands", 0ull),
          j.value("event_log_sha256", std::string()).c_str());
    }
    if (!f.run.out_dir.empty()) {
      fs::create_directories(f.run.out_dir);
      std::ofstream(fs::path(f.run.out_dir) / "launches.jsonl", std::ios::app) << j.dump() << "\n";
    }
    if (j.contains("world_died")) {
      ++world_deaths;
      std::cerr << "swarm launch: seed " << r.seed() << ": the world was "
                << j["world_died"].get<std::string>()
                << "; the result holds the history up to its death, checked\n";
    } else if (j.contains("checker") && !j["checker"].value("ok", false)) {
      ++unsound;
      std::cerr << "swarm launch: seed " << r.seed()
                << ": the history checker failed: " << j["checker"].dump() << "\n";
    }
    if (!j.value("fault_history", nlohmann::json::array()).empty() && !f.run.json)
      std::printf("  faults %zu  lost %llu  duplicated %llu  max re-route %.2f s\n",
                  j["fault_history"].size(), j.value("resources_lost", 0ull),
                  j.value("resources_duplicated", 0ull), j.value("max_reroute_s", 0.0));
  }
  if (view) linger(f.run, *view);
  if (failures) return 1;
  if (world_deaths) return kExitWorldDied;
  return unsound ? kExitLost : 0;
}

int cmd_interop(const std::string& junit, const orchestrator::InteropOptions& o) {
  const auto cases = orchestrator::run_interop(o);
  int failed = 0;
  for (const auto& c : cases) {
    std::printf("%-4s %-30s %5.1f s  %s\n", c.passed ? "ok" : "FAIL", c.name.c_str(), c.seconds,
                c.detail.c_str());
    failed += !c.passed;
  }
  std::printf("%zu cases, %d failed\n", cases.size(), failed);
  if (!junit.empty()) {
    std::ofstream out(junit);
    if (!out) throw std::runtime_error("cannot write " + junit);
    out << orchestrator::junit_xml(cases);
  }
  return failed ? 1 : 0;
}

struct EvolveFlags {
  RunFlags run;
  orchestrator::EvolveOptions options;
};

int cmd_evolve(EvolveFlags& f) {
  const Scenario s = load(f.run);
  if (f.run.overrides.seed) f.options.seed = *f.run.overrides.seed;
  f.options.threads = std::max(1u, f.run.threads);
  const fs::path out =
      f.run.out_dir.empty() ? fs::path("evolve-" + s.name()) : fs::path(f.run.out_dir);
  fs::create_directories(out);
  std::ofstream csv(out / "generations.csv");
  if (!csv) throw std::runtime_error("cannot write " + (out / "generations.csv").string());
  csv << orchestrator::generations_csv_header();
  std::fprintf(
      stderr,
      "swarm evolve: %s, %s, population %u x %u placements, %u to %u generations, %u threads\n",
      s.name().c_str(), algorithm_name(s.algorithm()).c_str(), f.options.population,
      f.options.placements, std::min(f.options.min_generations, f.options.max_generations),
      f.options.max_generations, f.options.threads);
  const auto result =
      orchestrator::evolve(s, f.options, [&](const orchestrator::GenerationStats& g) {
        csv << orchestrator::generations_csv_row(g) << std::flush;
        if (!f.run.quiet)
          std::fprintf(stderr, "generation %3u  best %8.4f  mean %8.4f  diversity %.3f  (%.1f s)\n",
                       g.generation, g.best, g.mean, g.diversity, g.wall_s);
      });
  char comment[512];
  std::snprintf(comment, sizeof comment,
                "swarm evolve %s --algorithm %s --seed %llu --population %u --placements %u%s: "
                "fitness %.4f resources "
                "per minute, %zu generations (%s)",
                s.name().c_str(), algorithm_name(s.algorithm()).c_str(),
                static_cast<unsigned long long>(f.options.seed), f.options.population,
                f.options.placements, f.options.from_scenario_set ? " --from-scenario-set" : "",
                result.best_fitness, result.generations.size(), result.stop_reason.c_str());
  write_file(out / "best.yaml", orchestrator::parameters_yaml(result.best, comment));
  std::printf("%s\nwritten: %s, %s (use it with `parameters_file: %s` in a scenario)\n", comment,
              (out / "generations.csv").c_str(), (out / "best.yaml").c_str(),
              fs::absolute(out / "best.yaml").c_str());
  return 0;
}

struct ExperimentFlags {
  std::string name;
  bool list = false;
  std::string scenarios = "scenarios";
  orchestrator::ExperimentOptions options;
  std::vector<std::string> series;
  bool quiet = false;
  bool traffic_rules = false;
  std::string shard;               // "K/N"
  std::vector<std::string> merge;  // shard folders
};

// The PNG and PDF figures of an experiment folder, by plot_experiment.py (plots/, copied beside
// this binary) with Debian's matplotlib; says so when they cannot be drawn.
void draw_figures(const std::string& out_dir) {
  const fs::path script =
      fs::path(orchestrator::this_executable()).parent_path() / "plot_experiment.py";
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (!fs::exists(script)) {
    std::fprintf(stderr, "swarm experiment: no PNG/PDF figures: %s is missing\n", script.c_str());
    return;
  }
  const int status = orchestrator::run_to_end({python, script.string(), out_dir});
  if (status < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    std::fprintf(stderr,
                 "swarm experiment: no PNG/PDF figures (%s said why above; apt-get install "
                 "python3-matplotlib); the SVGs are written\n",
                 script.filename().c_str());
}

int cmd_experiment(ExperimentFlags& f) {
  if (f.list || f.name.empty()) {
    for (const auto& e : orchestrator::experiments())
      std::printf("%-16s %s\n", e.name.c_str(), e.description.c_str());
    return f.list ? 0 : kExitInvalid;
  }
  if (!f.shard.empty()) f.options.shard = orchestrator::parse_shard(f.shard);
  auto e = orchestrator::make_experiment(f.name, f.scenarios);
  if (!f.series.empty()) e = orchestrator::only_series(std::move(e), f.series);
  if (f.traffic_rules) e = orchestrator::with_traffic_rules(std::move(e));
  if (f.options.out_dir.empty()) f.options.out_dir = "experiment-" + e.name;
  f.options.progress = !f.quiet;
  if (!f.merge.empty()) {
    std::cout << orchestrator::merge_experiment(e, f.options, f.merge) << std::flush;
    draw_figures(f.options.out_dir);
    return 0;
  }
  std::fprintf(stderr, "swarm experiment %s%s: %zu cells x %u replicates on %u threads -> %s\n",
               e.name.c_str(), f.shard.empty() ? "" : (", shard " + f.shard).c_str(),
               e.cells.size(), f.options.replicates, f.options.threads, f.options.out_dir.c_str());
  std::cout << orchestrator::run_experiment(e, f.options) << std::flush;
  if (f.shard.empty()) draw_figures(f.options.out_dir);
  return 0;
}

int cmd_check(const std::string& path) {
  Scenario s = load_scenario_file(path);
  check(s);
  make_layout(s);  // the bodies fit where they start (throws PlacementError)
  transport::dds::governance_rules(s, 0);  // the security block names only the swarm's topics
  std::cout << to_yaml(with_effective_parameters(s));
  return 0;
}

// A subcommand: its flags are bound to state that `run` shares.
struct Subcommand {
  CLI::App* app;
  std::function<int()> run;
};

Subcommand add_run(CLI::App& app) {
  auto f = std::make_shared<RunFlags>();
  auto* run = app.add_subcommand("run", "run a scenario in one process, reproducibly");
  add_override_flags(run, *f);
  run->add_option("--threads", f->threads,
                  "replicates run in parallel (results do not depend on it)")
      ->check(whole(1, 4096));
  run->add_flag("--json", f->json, "one JSON object per run, one per line, on stdout");
  run->add_option("--out", f->out_dir,
                  "write runs.csv, runs.jsonl and, per run, events.log, per_minute.csv, "
                  "arena.svg, frames.jsonl (swarm view DIR replays it), summary.json");
  run->add_flag("--quiet", f->quiet, "no progress bar");
  add_view_flags(run, *f);
  run->add_option("--speed", f->speed,
                  "with --view: times real time (0: as fast as it goes; the first replicate only)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  add_fault_flag(run, *f);
  return {run, [f] { return cmd_run(*f); }};
}

// How the processes of a launch find each other and what they tolerate.
void add_network_flags(CLI::App* lch, LaunchFlags& f) {
  namespace dds = transport::dds;
  // Fast DDS maps domain d to port 7400 + 250 d + ...: 232 is the last that fits below 65536.
  lch->add_option("--domain", f.options.domain, "DDS domain id, 0 to 232 (default: from the pid)")
      ->check(whole(0, 232));
  lch->add_flag("--multicast-data", f.options.multicast_data,
                "Cyclone-only swarms: multicast for data and endpoint discovery too");
  dds::add_choice(*lch, "--discovery", f.options.discovery, orchestrator::discovery_names(),
                  "roles (the default: each process discovers only the processes it has topics "
                  "with: robots never meet robots) | all (everyone discovers everyone, by "
                  "multicast) | server (--vendor fast: the world is a Fast DDS Discovery Server, "
                  "every other process its client); on loopback only");
  lch->add_option("--repair-ms", f.options.repair_ms,
                  "longest wait of a lost DDS sample for its repair, ms (Fast DDS writers "
                  "heartbeat this often); "
                  "0: 1000 on loopback, 20 with --netns");
  lch->add_flag("--netns", f.netns,
                "run the processes on 3 emulated hosts (network namespaces, unicast discovery)");
  lch->add_option("--netns-hosts", f.options.netns_hosts, "with --netns: this many hosts")
      ->check(whole(2, 200));
  f.rogue = dds::add_choice(*lch, "--rogue", f.rogue_vendor, dds::vendor_names(),
                            "a hostile participant of this vendor joins once the run has "
                            "started and sends forged and invalid messages (the rejections "
                            "are counted in the result)");
  dds::add_choice(*lch, "--rogue-identity", f.options.rogue_identity,
                  std::map<std::string, orchestrator::RogueIdentity>{
                      {"none", orchestrator::RogueIdentity::kNone},
                      {"foreign-ca", orchestrator::RogueIdentity::kForeignCa},
                      {"stolen-robot-key", orchestrator::RogueIdentity::kStolenRobotKey}},
                  "what the rogue holds: none (default; it forges on every topic), foreign-ca "
                  "(with --secure: a certificate and permissions from CAs of its own), "
                  "stolen-robot-key (robot-3's files; it tries to read robot-5's Sense, write a "
                  "Sense to it and write a depot status)");
  lch->add_option("--rogue-seconds", f.options.rogue_seconds, "how long the rogue sends")
      ->capture_default_str();
}

// How long a launch may take and how its processes are paced and scheduled.
void add_pacing_flags(CLI::App* lch, LaunchFlags& f) {
  lch->add_option("--timeout", f.options.timeout_s,
                  "wall-clock limit of a run, seconds (default: discovery + the duration at 2 "
                  "ticks/s in lock-step, "
                  "1.5 x in real time, + 60)")
      ->check(positive());
  lch->add_option("--ready-timeout", f.options.ready_timeout_s, "discovery limit, seconds")
      ->check(whole(1));
  lch->add_option("--start-rate", f.options.start_rate,
                  "body processes started per second (discovery of hundreds is paced)")
      ->check(positive());
  lch->add_option("--world-priority", f.options.world_fifo_priority,
                  "real-time mode: SCHED_FIFO priority of the world process where permitted (root "
                  "or CAP_SYS_NICE), 0: normal "
                  "scheduling; the result's world_scheduling says which it got")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();
  lch->add_option("--robot-nice", f.options.robot_nice,
                  "robots start this much nicer than the launcher (0-19), so that the world, the "
                  "depots and the launcher get the CPU first; at tick 0 they are brought back "
                  "where permitted (root, CAP_SYS_NICE); the result's robot_nice says which")
      ->check(CLI::Range(0, 19))
      ->capture_default_str();
}

Subcommand add_launch(CLI::App& app, const transport::dds::LogLevel& log_level) {
  namespace dds = transport::dds;
  auto f = std::make_shared<LaunchFlags>();
  auto* lch = app.add_subcommand(
      "launch",
      "run a scenario as one OS process per robot, per depot and for the world, over DDS");
  add_override_flags(lch, f->run);
  add_fault_flag(lch, f->run);
  dds::add_choice(*lch, "--vendor", f->options.vendor, orchestrator::vendor_mix_names(),
                  "mixed: alternate processes use the other vendor (default cyclone)");
  dds::add_choice(*lch, "--mode", f->options.mode, dds::mode_names(),
                  "lockstep: deterministic, equals swarm run (the default); realtime: the "
                  "scenario's tick rate on the wall clock");
  add_network_flags(lch, *f);
  add_pacing_flags(lch, *f);
  lch->add_flag("--secure", f->options.secure,
                "DDS Security: a PKI in the run folder; every process authenticates, may use "
                "only its role's topics, and encrypts (docs/security.md)");
  lch->add_flag("--keep", f->options.keep, "keep the run folder (logs, DDS configs, result)");
  lch->add_flag("--json", f->run.json, "one JSON object per run on stdout");
  lch->add_option("--out", f->run.out_dir, "append each run's JSON to DIR/launches.jsonl");
  add_view_flags(lch, f->run);
  return {lch, [f, &log_level] {
            if (f->netns && f->options.netns_hosts == 0) f->options.netns_hosts = 3;
            f->options.log_level = log_level;
            if (*f->rogue) f->options.rogue_vendor = f->rogue_vendor;
            return cmd_launch(*f);
          }};
}

// The replay's frames in a run folder (swarm run --out's per-run folder, a kept launch folder),
// or the file itself.
std::string frames_in(const std::string& dir) {
  const fs::path p = fs::is_directory(dir) ? fs::path(dir) / "frames.jsonl" : fs::path(dir);
  if (!fs::is_regular_file(p))
    throw ScenarioError({dir + ": no frames.jsonl there (written by swarm run --out DIR, in "
                               "each run's folder, and by swarm launch --keep or --view)"});
  return p.string();
}

Subcommand add_view(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto o = std::make_shared<orchestrator::ViewOptions>();
  auto* v = app.add_subcommand("view", "replay a finished run in the browser, from its frames");
  v->add_option("RUN_DIR", *dir, "a run's folder (or its frames.jsonl)")->required();
  v->add_option("--port", o->port, "port to serve on (0: any free port)")
      ->check(whole(0, 65535))
      ->capture_default_str();
  v->add_option("--host", o->host, "address to listen on")->capture_default_str();
  return {v, [dir, o] {
            o->replay = frames_in(*dir);
            orchestrator::ViewServer view(*o);
            std::cerr << "swarm view: " << o->replay << " at " << view.url()
                      << " (Ctrl-C to stop)\n";
            view.wait();
            return 0;
          }};
}

Subcommand add_interop(CLI::App& app) {
  auto junit = std::make_shared<std::string>();
  auto o = std::make_shared<orchestrator::InteropOptions>();
  auto* iop = app.add_subcommand(
      "interop",
      "DDS vendor interoperability matrix: every type, pub vendor x sub vendor, plain and with "
      "DDS Security, and what security must refuse");
  iop->add_option("--junit", *junit, "write a JUnit XML report here");
  iop->add_option("--domain", o->base_domain,
                  "first of the " + std::to_string(orchestrator::kInteropDomains) +
                      " DDS domains the cases take in turn")
      ->check(whole(0, transport::dds::max_domain({}) + 1 - orchestrator::kInteropDomains));
  iop->add_option("--timeout", o->case_timeout_s, "seconds per case");
  iop->add_flag("--secure,!--no-secure", o->secure,
                "also the DDS Security cells: every type secured, and what must be refused "
                "(default on)");
  iop->add_option("--refused-window", o->refused_window_s,
                  "seconds a publisher refused at authentication is watched for data")
      ->capture_default_str();
  return {iop, [junit, o] { return cmd_interop(*junit, *o); }};
}

Subcommand add_interop_peer(CLI::App& app) {
  auto a = std::make_shared<orchestrator::InteropPeerArgs>();
  auto* peer =
      app.add_subcommand("interop-peer", "the publisher side of one interop case (internal)");
  peer->group("");  // not listed in --help
  a->add_to(*peer);
  return {peer, [a] { return orchestrator::interop_peer(*a); }};
}

// The GA's own flags (ch. 3.5.1 / 5.5.2).
void add_ga_flags(CLI::App* evo, orchestrator::EvolveOptions& o) {
  const auto u32 = std::numeric_limits<std::uint32_t>::max();
  evo->add_option("--population", o.population, "genomes per generation")
      ->capture_default_str()
      ->check(whole(2, u32));
  evo->add_option("--generations", o.max_generations, "at most this many generations")
      ->capture_default_str()
      ->check(whole(1, u32));
  evo->add_option("--min-generations", o.min_generations, "no convergence stop before this many")
      ->capture_default_str()
      ->check(whole(0, u32));
  evo->add_option("--placements", o.placements,
                  "fitness: mean over this many random resource placements")
      ->capture_default_str()
      ->check(whole(1, u32));
  evo->add_flag("--from-scenario-set", o.from_scenario_set,
                "generation 0 holds the scenario's own parameter set in place of one random genome "
                "(refine a known set)");
}

Subcommand add_evolve(CLI::App& app) {
  auto f = std::make_shared<EvolveFlags>();
  auto* evo = app.add_subcommand(
      "evolve", "evolve the 7 parameters for a scenario with the GA of ch. 3.5.1 / 5.5.2");
  add_override_flags(evo, f->run);
  add_ga_flags(evo, f->options);
  evo->add_option("--threads", f->run.threads, "runs in parallel (results do not depend on it)")
      ->check(whole(1, 4096));
  evo->add_option("--out", f->run.out_dir,
                  "write generations.csv and best.yaml here (default evolve-NAME)");
  evo->add_flag("--quiet", f->run.quiet, "no progress lines");
  return {evo, [f] { return cmd_evolve(*f); }};
}

Subcommand add_experiment(CLI::App& app) {
  auto f = std::make_shared<ExperimentFlags>();
  auto* exq = app.add_subcommand(
      "experiment", "run an experiment set of the dissertation: CSV, statistics, plots");
  exq->add_option("NAME", f->name, "experiment (see --list)");
  exq->add_flag("--list", f->list, "name every experiment");
  exq->add_option("--replicates", f->options.replicates, "runs per cell")
      ->capture_default_str()
      ->check(whole(1, std::numeric_limits<std::uint32_t>::max()));
  exq->add_option("--seed", f->options.seed, "seed of the first replicate")
      ->capture_default_str()
      ->check(whole(0));
  exq->add_option("--threads", f->options.threads, "runs in parallel")->check(whole(1, 4096));
  exq->add_option("--out", f->options.out_dir, "output folder (default experiment-NAME)");
  exq->add_option("--scenarios", f->scenarios, "folder of the scenario files")
      ->capture_default_str();
  exq->add_option("--series", f->series,
                  "only these series, e.g. 'MPFA*,MPFA_T*' (the ideal ch. 6 variants)")
      ->delimiter(',');
  exq->add_flag("--quiet", f->quiet, "no progress bar");
  exq->add_flag(
      "--traffic-rules", f->traffic_rules,
      "ch. 6 sets: solid delivery depots start on their lanes and queue (transport.traffic_rules); "
      "the experiment is named NAME-traffic");
  exq->add_flag(
      "--resume", f->options.resume,
      "keep the runs already in the output folder's runs.csv and run only the missing ones "
      "(continue a stopped experiment, or add replicates)");
  exq->add_option("--shard", f->shard,
                  "K/N: run only shard K of N (run i, cells in order and seeds ascending, is in "
                  "shard i mod N + 1) into --out: runs.csv and shard.json, no statistics");
  exq->add_option("--merge", f->merge,
                  "the N folders of a --shard K/N run, merged into --out with the statistics and "
                  "figures of one run of them all (replicates and seed come from the shards)")
      ->excludes("--shard")
      ->excludes("--resume");
  return {exq, [f] { return cmd_experiment(*f); }};
}

int cmd_compose(const RunFlags& f, const orchestrator::ComposeOptions& o) {
  const Scenario s = load(f);
  const std::string file = orchestrator::write_compose(s, o, f.out_dir);
  const int services = 1 + s.robots().count() + s.depots().count();
  if (o.stack)
    std::printf(
        "written: %s (%d services)\nrun it:  docker stack deploy -c %s NAME   (on a manager)\n"
        "then:    swarm collect %s   (once the world's task is complete)\n",
        file.c_str(), services, file.c_str(), f.out_dir.c_str());
  else
    std::printf("written: %s (%d services)\nrun it:  docker-compose -f %s up\n", file.c_str(),
                services, file.c_str());
  return 0;
}

Subcommand add_compose(CLI::App& app) {
  namespace dds = transport::dds;
  auto f = std::make_shared<RunFlags>();
  auto o = std::make_shared<orchestrator::ComposeOptions>();
  auto* cmp = app.add_subcommand("compose",
                                 "write a docker-compose.yml (or with --stack a Docker Swarm "
                                 "stack.yml): one container per robot, depot and the world "
                                 "(docker/compose.md)");
  add_override_flags(cmp, *f);
  cmp->add_option("--out", f->out_dir, "folder for docker-compose.yml and run/")->required();
  dds::add_choice(*cmp, "--vendor", o->vendor, orchestrator::vendor_mix_names(),
                  "mixed: alternate services use the other vendor (default cyclone)");
  dds::add_choice(*cmp, "--mode", o->mode, dds::mode_names(), "lockstep | realtime (the default)");
  auto* subnet =
      cmp->add_option("--subnet", o->subnet,
                      std::string("the compose network (a /24; default ") + o->subnet +
                          "), or a stack's overlay (default " + orchestrator::kStackSubnet + ")");
  cmp->add_option("--image", o->image, "image with the binaries (docker/build-image.sh)")
      ->capture_default_str();
  cmp->add_option("--domain", o->domain, "DDS domain id")
      ->capture_default_str()
      ->check(whole(0, 232));
  cmp->add_option("--ready-timeout", o->ready_timeout_s, "discovery limit, seconds")
      ->capture_default_str();
  cmp->add_flag("--secure", o->secure,
                "DDS Security: a PKI in OUT/security/, each container mounting only its own "
                "certificate, key and permissions (docs/security.md)");
  cmp->add_flag("--stack", o->stack,
                "write stack.yml for docker stack deploy on a Docker Swarm instead: an overlay "
                "network, a service per body spread over the nodes, discovery by host name, the "
                "world on the manager (docker/compose.md)");
  cmp->add_option("--hub-constraint", o->hub_constraint,
                  "--stack: a placement constraint for the world and the depots, the hubs "
                  "(e.g. 'node.labels.swarm-hubs == true')")
      ->needs("--stack");
  return {cmp, [f, o, subnet] {
            if (o->stack && subnet->count() == 0) o->subnet = orchestrator::kStackSubnet;
            return cmd_compose(*f, *o);
          }};
}

// After a compose or stack run: the world's history replayed by the conservation checker, the
// verdict in DIR/run/summary.json beside the world's own result.
int cmd_collect(const std::string& dir) {
  const fs::path run = fs::path(dir) / "run";
  if (!fs::exists(run / "result.json"))
    throw std::runtime_error((run / "result.json").string() +
                             ": the world has written no result (is its container or task "
                             "complete? docker service ps NAME_world)");
  const Scenario s = load_scenario_file((run / "scenario.yaml").string());
  orchestrator::Harvest h{s, run.string(), {}, {}, 0, "", 0, "", {}};  // no launcher: no faults
  const nlohmann::json j = orchestrator::harvest(h);
  std::ofstream(run / "summary.json") << j.dump(2) << "\n";
  const bool ok = j["checker"].value("ok", false);
  std::printf("collected %d  lost %llu  duplicated %llu  dead %zu  history %s -> %s\n",
              j.value("collected", 0), j.value("resources_lost", 0ull),
              j.value("resources_duplicated", 0ull),
              j.value("dead", nlohmann::json::array()).size(), ok ? "sound" : "UNSOUND",
              (run / "summary.json").c_str());
  if (!ok)
    std::cerr << "swarm collect: the history checker failed: " << j["checker"].dump() << "\n";
  return ok ? 0 : kExitLost;
}

Subcommand add_collect(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto* col = app.add_subcommand(
      "collect",
      "after a swarm compose (or --stack) run: replay the world's history with the conservation "
      "checker and write OUT/run/summary.json (exit 5: a resource lost or counted twice)");
  col->add_option("OUT", *dir, "the folder swarm compose wrote")->required();
  return {col, [dir] { return cmd_collect(*dir); }};
}

Subcommand add_check(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  auto* chk = app.add_subcommand("check", "validate a scenario and print it with every default");
  chk->add_option("SCENARIO", *path, "scenario file (YAML)")->required();
  return {chk, [path] { return cmd_check(*path); }};
}

// Runs a command; what it throws becomes a message and an exit status.
int guarded(const std::function<int()>& run) {
  try {
    return run();
  } catch (const ScenarioError& e) {
    std::cerr << "swarm: " << e.what() << "\n";
    return kExitInvalid;
  } catch (const PlacementError& e) {
    std::cerr << "swarm: invalid scenario: " << e.what() << "\n";
    return kExitInvalid;
  } catch (const std::invalid_argument& e) {
    std::cerr << "swarm: " << e.what() << "\n";
    return kExitInvalid;
  } catch (const world::InvariantViolation& e) {
    std::cerr << "swarm: run stopped: invariant violated: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "swarm: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "swarm: the swarm foraging emulator (CPFA, MPFA) of Qi Lu's dissertation.\n"
      "Runs a scenario in one process at full speed; see README.md."};
  app.require_subcommand(1);
  transport::dds::LogLevel log_level = transport::dds::LogLevel::kInfo;
  const std::vector<Subcommand> commands{add_run(app),     add_launch(app, log_level),
                                         add_interop(app), add_interop_peer(app),
                                         add_evolve(app),  add_experiment(app),
                                         add_compose(app), add_collect(app),
                                         add_check(app),   add_view(app)};
  for (auto* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    transport::dds::add_log_level_flag(*sub, log_level);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitInvalid;
  }
  for (const auto& c : commands)
    if (*c.app)
      return guarded([&] {
        transport::dds::start_log("swarm", log_level);
        return c.run();
      });
  return 0;
}
