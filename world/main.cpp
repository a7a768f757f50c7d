// swarm-world: the world server. Owns the physical truth and the clock; in lock-step it waits
// for every live body's Command each tick, in real time it steps on the wall clock.
#include <fcntl.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "transport/dds/node.hpp"
#include "transport/dds/process_args.hpp"
#include "transport/dds/process_log.hpp"
#include "transport/dds/process_records.hpp"
#include "world/lapses.hpp"
#include "world/summary.hpp"
#include "world/world.hpp"

using namespace swarm;
namespace dds = swarm::transport::dds;
using SteadyClock = std::chrono::steady_clock;

namespace {

double seconds_since(SteadyClock::time_point t) {
  return std::chrono::duration<double>(SteadyClock::now() - t).count();
}

double ms_since(SteadyClock::time_point t) {
  return 1000.0 * seconds_since(t);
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

struct Loop {
  std::uint64_t overruns = 0, late_robot = 0, late_depot = 0, commands = 0, pauses = 0;
  DurationHistogram start_delay, publish, step;
  std::vector<std::string> dead;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-world: the world server of a distributed swarm run"};
  auto args = dds::ProcessArgs::of(dds::Role::kWorld);
  args.add_to(app);
  CLI11_PARSE(app, argc, argv);
  const dds::Mode mode = args.mode;
  int clock_fd = args.clock_fd;
  try {
    dds::start_log("world", args);
    const Scenario s = load_scenario_file(args.scenario);
    check(s);
    dds::install_stop_handler();
    std::signal(SIGPIPE, SIG_IGN);  // the launcher's clock pipe may close first
    const Layout layout = make_layout(s);
    world::WorldOptions wopt;
    wopt.radio_manifests = mode == dds::Mode::kLockstep;
    wopt.keep_event_lines = !args.events.empty();
    if (clock_fd >= 0) fcntl(clock_fd, F_SETFL, fcntl(clock_fd, F_GETFL) | O_NONBLOCK);
    world::World w(s, layout, wopt);
    const auto& keys = w.bodies();
    dds::DdsWorldLink link(dds::link_config(s, args), keys);

    const auto discovery_start = SteadyClock::now();
    if (!link.handshake(discovery_start + std::chrono::seconds(args.ready_timeout_s))) {
      spdlog::error("discovery timed out: {} of {} bodies answered", link.ready().size(),
                    keys.size());
      return 4;
    }
    const double discovery_s = seconds_since(discovery_start);
    spdlog::info("discovery: {} bodies in {:.2f} s", keys.size(), discovery_s);
    // After discovery, which a FIFO world would slow down by starving the bodies' discovery.
    const bool fifo = mode == dds::Mode::kRealtime && args.realtime_priority > 0 &&
                      run_fifo(args.realtime_priority);
    link.announce({0, 0.0, RunPhase::kRunning});

    std::vector<std::uint32_t> died_at(keys.size(), 0);
    std::vector<const Command*> commands(keys.size(), nullptr);
    Sense sense;
    Loop loop;
    auto mark_dead = [&](std::size_t i, const char* why) {
      if (!w.alive(i)) return;
      died_at[i] = w.tick();
      w.set_alive(i, false, why);
      link.release(keys[i]);  // its restarted process will command under a new writer
      loop.dead.push_back(body_name(keys[i]) + ": " + why);
      spdlog::warn("{} {}: declared dead", body_name(keys[i]), why);
    };
    // Real time: a body whose Commands answer Senses newer than its death is back (continued
    // after a stop, or restarted); it rejoins with whatever the world still holds for it.
    auto rejoin = [&](std::size_t i) {
      w.set_alive(i, true, "rejoined");
      spdlog::info("{} rejoined", body_name(keys[i]));
    };
    // The event log grows on disk as the run goes: a world killed mid-run leaves what it knew.
    std::ofstream events_out;
    if (!args.events.empty()) events_out.open(args.events);
    std::size_t events_written = 0;
    auto write_events = [&] {
      const auto& lines = w.events().lines();
      if (!events_out || events_written == lines.size()) return;
      for (; events_written < lines.size(); ++events_written)
        events_out << lines[events_written] << "\n";
      events_out.flush();
    };
    auto report_clock = [&](std::uint32_t t) {
      write_events();
      if (clock_fd < 0 || t % 4 != 0) return;
      dds::ClockRecord r{t, {}};
      for (std::uint32_t i = 0; i < w.robot_count(); ++i)
        if (w.alive(i) && w.carrying(i)) r.carrying.push_back(i);
      const std::string line = dds::to_line(r);
      if (write(clock_fd, line.data(), line.size()) < 0 && errno == EPIPE) clock_fd = -1;
    };
    auto index_of = [&](BodyKey k) {
      return static_cast<std::size_t>(std::find(keys.begin(), keys.end(), k) - keys.begin());
    };
    // A lapsed lease makes a body suspect, dead after a further lease unheard (world/lapses.hpp).
    world::LapseJudge lapses(std::chrono::duration_cast<SteadyClock::duration>(
        std::chrono::duration<double>(s.radio().liveliness_lease_s())));
    auto judge_lapses = [&](std::vector<BodyKey>& now_lost) {
      const auto now = SteadyClock::now();
      for (BodyKey k : now_lost) {
        const std::size_t i = index_of(k);
        if (w.alive(i)) lapses.lapsed(i, link.tokens(k), now);
      }
      now_lost.clear();
      for (std::size_t i : lapses.judge([&](std::size_t j) { return link.tokens(keys[j]); }, now))
        mark_dead(i, "lost liveliness");
    };
    // Commands are gathered on the DDS receive thread; the main thread is woken once a tick's
    // set is complete rather than once per command.
    std::vector<BodyKey> lost;
    std::uint32_t awaited = 0;
    auto complete = [&](std::uint32_t t) {
      for (std::size_t i = 0; i < keys.size(); ++i)
        if (w.alive(i) && link.command(keys[i], t) == nullptr) return false;
      return true;
    };
    dds::Reactor reactor([&] {  // wakes the main thread when the awaited tick is complete
      for (BodyKey k : link.poll()) lost.push_back(k);
      return !lost.empty() || (mode == dds::Mode::kLockstep && complete(awaited));
    });
    link.on_data([&reactor] { reactor.on_data(); });
    const double hz = s.timing().tick_rate_hz();
    const auto period =
        std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(1.0 / hz));
    const auto run_start = SteadyClock::now();
    auto scheduled = run_start;

    while (!w.finished() && !dds::stop_requested()) {
      const std::uint32_t t = w.tick();
      dds::set_log_tick(t);
      report_clock(t);
      {
        std::lock_guard<std::mutex> lock(reactor.work_mutex());
        link.set_tick(t);
      }
      if (mode == dds::Mode::kRealtime &&
          SteadyClock::now() - scheduled > std::chrono::seconds(1)) {
        ++loop.pauses;  // stopped (a fault) or starved: go on from now rather than race to catch up
        scheduled = SteadyClock::now();
      }
      if (mode == dds::Mode::kRealtime && SteadyClock::now() - scheduled > period)
        ++loop.overruns;  // this tick started more than one period late
      if (mode == dds::Mode::kRealtime) loop.start_delay.add(ms_since(scheduled));
      const auto publish_start = SteadyClock::now();
      {
        std::lock_guard<std::mutex> lock(reactor.work_mutex());
        awaited = t;
        for (std::size_t i = 0; i < keys.size(); ++i) {
          if (!w.alive(i) && mode == dds::Mode::kLockstep)
            continue;  // real time: the dead may come back
          w.sense(i, sense);
          link.publish(sense);
        }
      }
      loop.publish.add(ms_since(publish_start));
      if (mode == dds::Mode::kLockstep) {
        const auto tick_start = SteadyClock::now();
        while (true) {
          {
            std::lock_guard<std::mutex> lock(reactor.work_mutex());
            for (BodyKey k : link.poll()) lost.push_back(k);
            judge_lapses(lost);
            if (complete(t) || dds::stop_requested()) break;
            if (seconds_since(tick_start) > args.stall_timeout_s) {
              for (std::size_t i = 0; i < keys.size(); ++i)
                if (w.alive(i) && link.command(keys[i], t) == nullptr) {
                  mark_dead(i, "sent no command");
                  lapses.forget(i);
                }
              break;
            }
          }
          reactor.wait(std::chrono::milliseconds(5));
        }
      } else {
        scheduled += period;
        while (SteadyClock::now() < scheduled)
          reactor.wait(std::chrono::duration_cast<std::chrono::microseconds>(scheduled -
                                                                             SteadyClock::now()));
      }
      std::lock_guard<std::mutex> lock(reactor.work_mutex());
      for (BodyKey k : link.poll()) lost.push_back(k);
      judge_lapses(lost);
      for (std::size_t i = 0; i < keys.size(); ++i) {
        if (mode == dds::Mode::kLockstep) {
          commands[i] = w.alive(i) ? link.command(keys[i], t) : nullptr;
        } else {
          // The newest command of each body; one older than this tick is late, and the body
          // keeps doing what it said last.
          const Command* newest = link.latest(keys[i]);
          if (!w.alive(i) && newest != nullptr && newest->tick > died_at[i]) rejoin(i);
          commands[i] = w.alive(i) ? newest : nullptr;
          if (w.alive(i) && (commands[i] == nullptr || commands[i]->tick != t))
            ++(is_depot(keys[i]) ? loop.late_depot : loop.late_robot);
        }
        loop.commands += commands[i] != nullptr;
      }
      const auto step_start = SteadyClock::now();
      w.step(commands);
      loop.step.add(ms_since(step_start));
    }
    reactor.close();
    link.on_data(nullptr);
    const double loop_s = seconds_since(run_start);
    spdlog::info("the run is over: {} ticks in {:.1f} s, {} collected", w.tick(), loop_s,
                 w.metrics().resources_collected);
    w.finish();
    for (int k = 0; k < 5; ++k) {  // the bodies leave when they hear it; say it a few times
      link.announce({w.tick(), w.sim_time(), RunPhase::kFinished});
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }

    nlohmann::json j = world::run_summary(s, layout, w.metrics());
    const auto& st = link.stats();
    j["mode"] = dds::mode_name(mode);
    j["world_vendor"] = dds::vendor_name(args.vendor);
    j["discovery_s"] = discovery_s;
    j["loop_wall_s"] = loop_s;
    j["ticks_per_s"] = loop_s > 0 ? w.metrics().ticks / loop_s : 0.0;
    j["robot_ticks_per_s"] =
        loop_s > 0 ? layout.robots.size() * double(w.metrics().ticks) / loop_s : 0.0;
    j["world_scheduling"] = fifo ? "fifo" : "other";
    j["world_overruns"] = loop.overruns;
    j["world_pauses"] = loop.pauses;
    j["late_commands"] = loop.late_robot + loop.late_depot;
    j["late_commands_of"] = {{"robots", loop.late_robot}, {"depots", loop.late_depot}};
    j["commands"] = loop.commands;
    auto summary = [](const DurationHistogram& h) {
      auto r = [](double ms) { return std::round(ms * 100) / 100; };
      return nlohmann::json{
          {"p50", r(h.quantile_ms(0.5))}, {"p99", r(h.quantile_ms(0.99))}, {"max", r(h.max_ms())}};
    };
    // Where a tick's time goes: the world's wake-up delay (real time), sending every Sense,
    // stepping the physics, and each Command's arrival after its tick began.
    j["timing_ms"] = {{"publish_senses", summary(loop.publish)},
                      {"step", summary(loop.step)},
                      {"command_delay", summary(link.command_delay())}};
    if (mode == dds::Mode::kRealtime) j["timing_ms"]["start_delay"] = summary(loop.start_delay);
    j["messages"] = {{"sense", st.senses},         {"command", st.commands},
                     {"pheromone", st.pheromones}, {"depot_status", st.depot_status},
                     {"pose", st.poses},           {"discovery_probes", st.probes}};
    j["dead"] = loop.dead;
    j["lapses_survived"] = lapses.survived();
    j["rejected"] = dds::rejections_json(st.rejected);
    j["stopped"] = dds::stop_requested().load();
    write_events();
    std::ofstream out(args.result);
    out << j.dump(2) << "\n";
    return dds::stop_requested() ? 3 : 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
