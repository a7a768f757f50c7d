// swarm-world: the world server. Owns the physical truth and the clock: its WorldServer loop
// (world/server.hpp) runs the tick protocol over DDS, in lock-step or on the wall clock.
#include <fcntl.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "transport/dds/named_network.hpp"
#include "transport/dds/node.hpp"
#include "transport/dds/process_args.hpp"
#include "transport/dds/process_log.hpp"
#include "transport/dds/process_records.hpp"
#include "world/frame.hpp"
#include "world/server.hpp"
#include "world/summary.hpp"
#include "world/world.hpp"

using namespace swarm;
namespace dds = swarm::transport::dds;
using SteadyClock = std::chrono::steady_clock;

namespace {

double seconds_since(SteadyClock::time_point t) {
  return std::chrono::duration<double>(SteadyClock::now() - t).count();
}

// Every thread of this process (the DDS stack's receive threads too) to SCHED_FIFO at
// `priority`; false, and nothing changed, where that is not permitted.
bool run_fifo(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0) return false;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    const pid_t tid = static_cast<pid_t>(std::stol(task.path().filename().string()));
    sched_setscheduler(tid, SCHED_FIFO, &p);  // a thread that ended meanwhile: nothing to do
  }
  return true;
}

// The views' frames (world/frame.hpp): the replay's every frame period to --frames, the live
// view's down the launcher's pipe at most every 40 ms of wall clock (a dropped one makes the
// next one whole); and the world's live record (--live).
class Frames {
 public:
  Frames(const dds::ProcessArgs& args, std::shared_ptr<dds::RecordPipe> pipe)
      : live_(args.live_frames ? std::move(pipe) : nullptr),
        realtime_(args.mode == dds::Mode::kRealtime),
        record_(args.live) {
    if (!args.frames.empty()) file_.open(args.frames);
  }
  void take(const world::World& w, const world::ServerCounters& counters) {
    if (w.tick() == 0) scene(w);
    if (file_.is_open() && w.tick() % world::frame_period(w) == 0)
      file_ << replay_.frame(w, false, 0, {.timeline = &counters.timeline});
    if (live_) live(w, counters);
    if (record_.due()) record(w, counters);
  }

 private:
  void live(const world::World& w, const world::ServerCounters& counters) {
    if (!pace_.due(w, SteadyClock::now())) return;
    const auto wall_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                             std::chrono::system_clock::now().time_since_epoch())
                             .count();
    const world::FrameExtras extras{.late = realtime_ ? &counters.late_by_body : nullptr,
                                    .timeline = &counters.timeline};
    whole_ = !live_->send(live_builder_.frame(w, whole_, wall_ms, extras), true);
  }

  // The world's traffic, as its loop counted it: Senses out, the Commands it took in.
  void record(const world::World& w, const world::ServerCounters& counters) {
    dds::LiveRecord r;
    r.process = "world";
    r.tick = w.tick();
    r.published.sense = counters.senses;
    r.received.command = counters.commands;
    if (!record_.write(r)) spdlog::warn("cannot write {}", record_.path());
  }

  void scene(const world::World& w) {
    const std::string line = world::scene_line(w);
    if (file_.is_open()) file_ << line;
    if (live_) live_->send(line, false);
  }
  std::shared_ptr<dds::RecordPipe> live_;
  bool realtime_;
  dds::LiveWriter record_;
  std::ofstream file_;
  world::FrameBuilder replay_, live_builder_;
  world::LivePace pace_;
  bool whole_ = true;
};

// The loop's options from the flags; the clock record and the live frames go down the
// launcher's pipe, if any.
world::ServerOptions server_options(const dds::ProcessArgs& args) {
  world::ServerOptions o;
  o.mode = args.mode;
  o.stall_timeout_s = args.stall_timeout_s;
  o.events_path = args.events;
  o.stop = &dds::stop_requested();
  o.tick_started = [](std::uint32_t t) { dds::set_log_tick(t); };
  auto pipe = std::make_shared<dds::RecordPipe>(args.clock_fd);
  if (args.clock_fd >= 0)
    o.clock = [pipe](std::uint32_t t, const std::vector<std::uint32_t>& c) {
      pipe->send(dds::to_line(dds::ClockRecord{t, c}), false);
    };
  if (args.live_frames || !args.frames.empty() || !args.live.empty())
    o.frame = [frames = std::make_shared<Frames>(args, pipe)](
                  const world::World& w, const world::ServerCounters& c) { frames->take(w, c); };
  return o;
}

// The run's result: the summary, the loop's pace and counters, and the DDS link's counts.
nlohmann::json result(const world::World& w, const world::WorldServer& server,
                      const dds::DdsWorldLink& link, const dds::ProcessArgs& args) {
  nlohmann::json j = world::run_summary(w.scenario(), w.layout(), w.metrics());
  server.report(j);
  const auto& st = link.stats();
  j["mode"] = dds::mode_name(args.mode);
  j["world_vendor"] = dds::vendor_name(args.vendor);
  j["timing_ms"]["command_delay"] = world::histogram_json(link.command_delay());
  j["messages"] = {{"sense", st.senses},         {"command", st.commands},
                   {"pheromone", st.pheromones}, {"depot_status", st.depot_status},
                   {"pose", st.poses},           {"discovery_probes", st.probes}};
  j["rejected"] = dds::rejections_json(st.rejected);
  j["stopped"] = dds::stop_requested().load();
  return j;
}

// The tick loop between the handshake and the end; returns the run's result.
nlohmann::json serve(world::World& w, dds::DdsWorldLink& link, const dds::ProcessArgs& args) {
  // After discovery, which a FIFO world would slow down by starving the bodies' discovery.
  const bool fifo = args.mode == dds::Mode::kRealtime && args.realtime_priority > 0 &&
                    run_fifo(args.realtime_priority);
  link.announce({0, 0.0, RunPhase::kRunning});
  world::WorldServer server(w, link, server_options(args));
  const auto run_start = SteadyClock::now();
  server.run();
  const double loop_s = seconds_since(run_start);
  spdlog::info("the run is over: {} ticks in {:.1f} s, {} collected", w.tick(), loop_s,
               w.metrics().resources_collected);
  w.finish();
  for (int k = 0; k < 5; ++k) {  // the bodies leave when they hear it; say it a few times
    link.announce({w.tick(), w.sim_time(), RunPhase::kFinished});
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  nlohmann::json j = result(w, server, link, args);
  const double ticks = w.metrics().ticks;
  j["world_scheduling"] = fifo ? "fifo" : "other";
  j["loop_wall_s"] = loop_s;
  j["ticks_per_s"] = loop_s > 0 ? ticks / loop_s : 0.0;
  j["robot_ticks_per_s"] = loop_s > 0 ? w.layout().robots.size() * ticks / loop_s : 0.0;
  server.write_events();
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-world: the world server of a distributed swarm run"};
  auto args = dds::ProcessArgs::of(dds::Role::kWorld);
  args.add_to(app);
  CLI11_PARSE(app, argc, argv);
  try {
    dds::start_log("world", args);
    const dds::NamedNetworkFiles network(args, "world");  // --dds-network: Docker Swarm
    const Scenario s = load_scenario_file(args.scenario);
    check(s);
    dds::install_stop_handler();
    std::signal(SIGPIPE, SIG_IGN);  // the launcher's clock pipe may close first
    const Layout layout = make_layout(s);
    world::WorldOptions wopt;
    wopt.radio_manifests = args.mode == dds::Mode::kLockstep;
    wopt.keep_event_lines = !args.events.empty() || args.live_frames || !args.frames.empty();
    world::World w(s, layout, wopt);
    dds::DdsWorldLink link(dds::link_config(s, args), w.bodies());

    const auto discovery_start = SteadyClock::now();
    const auto ready_by = discovery_start + std::chrono::seconds(args.ready_timeout_s);
    if (!link.handshake(ready_by, &dds::stop_requested())) {
      if (dds::stop_requested()) {  // stopped during discovery: no result to write
        spdlog::info("stopped during discovery: {} of {} bodies had answered", link.ready().size(),
                     w.bodies().size());
        return 3;
      }
      spdlog::error("discovery timed out: {} of {} bodies answered", link.ready().size(),
                    w.bodies().size());
      return 4;
    }
    const double discovery_s = seconds_since(discovery_start);
    spdlog::info("discovery: {} bodies in {:.2f} s", w.bodies().size(), discovery_s);
    nlohmann::json j = serve(w, link, args);
    j["discovery_s"] = discovery_s;
    std::ofstream out(args.result);
    out << j.dump(2) << "\n";
    return dds::stop_requested() ? 3 : 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
