// The world server's tick loop over any ServerLink: Senses out, Commands in, deaths judged, the
// World stepped. swarm-world runs it over DDS; tests run it over the in-process Bus.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/histogram.hpp"
#include "transport/bus.hpp"
#include "transport/reactor.hpp"
#include "world/lapses.hpp"
#include "world/world.hpp"

namespace swarm::world {

struct ServerCounters;

struct ServerOptions {
  transport::Mode mode = transport::Mode::kLockstep;
  double stall_timeout_s = 20;  // lock-step: a body silent this long is declared dead
  std::string events_path;      // the event log, grown on disk as the run goes (empty: none)
  const std::atomic<bool>* stop = nullptr;  // set (by a signal): leave the loop at once
  // At the start of each tick (the logs' tick), and every 4th with the robots that carry (the
  // launcher's clock record): the process's business, not the loop's.
  std::function<void(std::uint32_t tick)> tick_started;
  std::function<void(std::uint32_t tick, const std::vector<std::uint32_t>& carrying)> clock;
  // At the start of each tick, before its Senses: the views' frames (world/frame.hpp).
  std::function<void(const World& world, const ServerCounters& counters)> frame;
};

// What the loop counted, for the run's result.
struct ServerCounters {
  std::uint64_t overruns = 0, late_robot = 0, late_depot = 0, commands = 0, pauses = 0;
  std::uint64_t senses = 0;                      // Senses published
  DurationHistogram start_delay, publish, step;  // ms: real-time wake-up, Senses out, physics
  std::vector<std::string> dead;                 // "robot-3: sent no command", in order
  std::vector<std::uint64_t> late_by_body;       // real time: late commands, as World::bodies()
  // What the loop saw that the World's event log does not hold, as timeline lines for the views:
  // "TICK lapse robot-3" (its lease lapsed: suspect), "TICK lapse_survived robot-3" (heard again).
  std::vector<std::string> timeline;
};

// {"p50", "p99", "max"} of `h`, in ms rounded to 0.01: the result's timing fields.
nlohmann::json histogram_json(const DurationHistogram& h);

// Tick t: Sense(t) to every body; then, in lock-step, every live body's Command(t) (a body silent
// for the stall timeout is declared dead), in real time the newest Command of each body when the
// wall-clock period is up (an older one is late, a newer one from a dead body is its rejoin);
// lapsed liveliness judged by LapseJudge; then the World steps.
class WorldServer {
 public:
  WorldServer(World& world, transport::ServerLink& link, ServerOptions options);
  ~WorldServer();
  WorldServer(const WorldServer&) = delete;
  WorldServer& operator=(const WorldServer&) = delete;

  // Ticks until the stop rule or a stop request, woken by the link's data (Reactor).
  void run();
  // One tick in two halves, so that a caller (a test over the in-process Bus) can step the bodies
  // between them: begin_tick sends Sense(t), end_tick gathers Command(t) and steps the World.
  void begin_tick();
  void end_tick();
  bool done() const;  // the World finished, or a stop was requested

  // Appends the event lines not yet written to the events file.
  void write_events();
  const ServerCounters& counters() const { return counters_; }
  std::uint64_t lapses_survived() const { return lapses_.survived(); }
  // The loop's counters and timing histograms, as fields of the run's result.
  void report(nlohmann::json& result) const;

 private:
  bool stop_requested() const { return options_.stop != nullptr && options_.stop->load(); }
  void report_clock(std::uint32_t t);
  void pace();
  void publish_senses(std::uint32_t t);
  void await_commands(std::uint32_t t);
  void await_period();
  void gather_commands(std::uint32_t t);
  void take_lapses();
  void judge_lapses();
  void note_lapse(std::size_t i, const char* kind);
  bool complete(std::uint32_t t);
  void mark_dead(std::size_t i, const char* why);
  void rejoin(std::size_t i);
  std::size_t index_of(BodyKey key) const;

  using SteadyClock = std::chrono::steady_clock;
  World& world_;
  transport::ServerLink& link_;
  ServerOptions options_;
  const std::vector<BodyKey>& keys_;
  SteadyClock::duration period_;  // real time: one tick of the scenario's rate
  SteadyClock::time_point scheduled_;
  std::vector<std::uint32_t> died_at_;  // real time: a Command answering a later Sense rejoins
  std::vector<const Command*> commands_;
  std::vector<std::uint32_t> carrying_;
  Sense sense_;
  ServerCounters counters_;
  LapseJudge lapses_;
  std::vector<BodyKey> lost_;  // lapsed, not yet judged; filled on the link's thread too
  std::uint32_t awaited_ = 0;  // the tick whose complete Commands wake the loop (lock-step)
  std::ofstream events_out_;
  std::size_t events_written_ = 0;
  // Commands are gathered on the link's receive thread; the loop is woken once a tick's set is
  // complete rather than once per Command.
  transport::Reactor reactor_;
};

}  // namespace swarm::world
