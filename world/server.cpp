// The world server's tick loop (world/server.hpp): the protocol swarm-world runs over DDS.
#include "world/server.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace swarm::world {

namespace {

using SteadyClock = std::chrono::steady_clock;

template <class Duration>
SteadyClock::duration steady(Duration d) {
  return std::chrono::duration_cast<SteadyClock::duration>(d);
}

double seconds_since(SteadyClock::time_point t) {
  return std::chrono::duration<double>(SteadyClock::now() - t).count();
}

double ms_since(SteadyClock::time_point t) {
  return 1000.0 * seconds_since(t);
}

}  // namespace

nlohmann::json histogram_json(const DurationHistogram& h) {
  auto r = [](double ms) { return std::round(ms * 100) / 100; };
  return nlohmann::json{
      {"p50", r(h.quantile_ms(0.5))}, {"p99", r(h.quantile_ms(0.99))}, {"max", r(h.max_ms())}};
}

WorldServer::WorldServer(World& world, transport::ServerLink& link, ServerOptions options)
    : world_(world),
      link_(link),
      options_(std::move(options)),
      keys_(world.bodies()),
      period_(
          steady(std::chrono::duration<double>(1.0 / world.scenario().timing().tick_rate_hz()))),
      scheduled_(SteadyClock::now()),
      died_at_(keys_.size(), 0),
      commands_(keys_.size(), nullptr),
      lapses_(steady(std::chrono::duration<double>(world.scenario().radio().liveliness_lease_s()))),
      reactor_([this] {  // wakes the loop when the awaited tick is complete
        for (BodyKey k : link_.poll()) lost_.push_back(k);
        return !lost_.empty() ||
               (options_.mode == transport::Mode::kLockstep && complete(awaited_));
      }) {
  counters_.late_by_body.assign(keys_.size(), 0);
  if (!options_.events_path.empty()) events_out_.open(options_.events_path);
}

WorldServer::~WorldServer() {
  reactor_.close();
  link_.on_data(nullptr);
}

void WorldServer::run() {
  link_.on_data([this] { reactor_.on_data(); });
  scheduled_ = SteadyClock::now();
  while (!done()) {
    begin_tick();
    end_tick();
  }
  reactor_.close();
  link_.on_data(nullptr);
}

bool WorldServer::done() const {
  return world_.finished() || stop_requested();
}

void WorldServer::begin_tick() {
  const std::uint32_t t = world_.tick();
  if (options_.tick_started) options_.tick_started(t);
  report_clock(t);
  if (options_.frame) options_.frame(world_, counters_);
  {
    std::lock_guard<std::mutex> lock(reactor_.work_mutex());
    link_.set_tick(t);
  }
  if (options_.mode == transport::Mode::kRealtime) pace();
  publish_senses(t);
}

void WorldServer::end_tick() {
  const std::uint32_t t = world_.tick();
  if (options_.mode == transport::Mode::kLockstep)
    await_commands(t);
  else
    await_period();
  std::lock_guard<std::mutex> lock(reactor_.work_mutex());
  take_lapses();
  judge_lapses();
  gather_commands(t);
  const auto step_start = SteadyClock::now();
  world_.step(commands_);
  counters_.step.add(ms_since(step_start));
}

// The event log grows on disk as the run goes: a world killed mid-run leaves what it knew.
void WorldServer::write_events() {
  const auto& lines = world_.events().lines();
  if (!events_out_ || events_written_ == lines.size()) return;
  for (; events_written_ < lines.size(); ++events_written_)
    events_out_ << lines[events_written_] << "\n";
  events_out_.flush();
}

void WorldServer::report_clock(std::uint32_t t) {
  write_events();
  if (!options_.clock || t % 4 != 0) return;
  carrying_.clear();
  for (std::uint32_t i = 0; i < world_.robot_count(); ++i)
    if (world_.alive(i) && world_.carrying(i)) carrying_.push_back(i);
  options_.clock(t, carrying_);
}

// Real time: counts a late start; after a long gap goes on from now rather than race to catch up.
void WorldServer::pace() {
  if (SteadyClock::now() - scheduled_ > std::chrono::seconds(1)) {
    ++counters_.pauses;  // stopped (a fault) or starved
    scheduled_ = SteadyClock::now();
  }
  if (SteadyClock::now() - scheduled_ > period_) ++counters_.overruns;  // over a period late
  counters_.start_delay.add(ms_since(scheduled_));
}

void WorldServer::publish_senses(std::uint32_t t) {
  const auto publish_start = SteadyClock::now();
  {
    std::lock_guard<std::mutex> lock(reactor_.work_mutex());
    awaited_ = t;
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      if (!world_.alive(i) && options_.mode == transport::Mode::kLockstep)
        continue;  // real time: the dead may come back
      world_.sense(i, sense_);
      link_.publish(sense_);
      ++counters_.senses;
    }
  }
  counters_.publish.add(ms_since(publish_start));
}

// Lock-step: until every live body's Command(t) is in; those silent for the stall timeout die.
void WorldServer::await_commands(std::uint32_t t) {
  const auto tick_start = SteadyClock::now();
  while (true) {
    {
      std::lock_guard<std::mutex> lock(reactor_.work_mutex());
      take_lapses();
      judge_lapses();
      if (complete(t) || stop_requested()) break;
      if (seconds_since(tick_start) > options_.stall_timeout_s) {
        for (std::size_t i = 0; i < keys_.size(); ++i)
          if (world_.alive(i) && link_.command(keys_[i], t) == nullptr) {
            mark_dead(i, "sent no command");
            lapses_.forget(i);
          }
        break;
      }
    }
    reactor_.wait(std::chrono::milliseconds(5));
  }
}

void WorldServer::await_period() {
  scheduled_ += period_;
  while (SteadyClock::now() < scheduled_)
    reactor_.wait(
        std::chrono::duration_cast<std::chrono::microseconds>(scheduled_ - SteadyClock::now()));
}

void WorldServer::gather_commands(std::uint32_t t) {
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (options_.mode == transport::Mode::kLockstep) {
      commands_[i] = world_.alive(i) ? link_.command(keys_[i], t) : nullptr;
    } else {
      // The newest command of each body; one older than this tick is late, and the body keeps
      // doing what it said last.
      const Command* newest = link_.latest(keys_[i]);
      if (!world_.alive(i) && newest != nullptr && newest->tick > died_at_[i]) rejoin(i);
      commands_[i] = world_.alive(i) ? newest : nullptr;
      if (world_.alive(i) && (commands_[i] == nullptr || commands_[i]->tick != t)) {
        ++(is_depot(keys_[i]) ? counters_.late_depot : counters_.late_robot);
        ++counters_.late_by_body[i];
      }
    }
    counters_.commands += commands_[i] != nullptr;
  }
}

void WorldServer::take_lapses() {
  for (BodyKey k : link_.poll()) lost_.push_back(k);
}

// A lapsed lease makes a body suspect, dead after a further lease unheard (world/lapses.hpp).
void WorldServer::judge_lapses() {
  const auto now = SteadyClock::now();
  for (BodyKey k : lost_) {
    const std::size_t i = index_of(k);
    if (world_.alive(i) && lapses_.lapsed(i, link_.tokens(k), now)) note_lapse(i, "lapse");
  }
  lost_.clear();
  for (std::size_t i : lapses_.judge([&](std::size_t j) { return link_.tokens(keys_[j]); }, now))
    mark_dead(i, "lost liveliness");
  for (std::size_t i : lapses_.take_cleared()) note_lapse(i, "lapse_survived");
}

void WorldServer::note_lapse(std::size_t i, const char* kind) {
  counters_.timeline.push_back(std::to_string(world_.tick()) + " " + kind + " " +
                               body_name(keys_[i]));
}

bool WorldServer::complete(std::uint32_t t) {
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (world_.alive(i) && link_.command(keys_[i], t) == nullptr) return false;
  return true;
}

void WorldServer::mark_dead(std::size_t i, const char* why) {
  if (!world_.alive(i)) return;
  died_at_[i] = world_.tick();
  world_.set_alive(i, false, why);
  link_.release(keys_[i]);  // its restarted process will command under a new writer
  counters_.dead.push_back(body_name(keys_[i]) + ": " + why);
  spdlog::warn("{} {}: declared dead", body_name(keys_[i]), why);
}

// Real time: a body whose Commands answer Senses newer than its death is back (continued after a
// stop, or restarted); it rejoins with whatever the world still holds for it.
void WorldServer::rejoin(std::size_t i) {
  world_.set_alive(i, true, "rejoined");
  spdlog::info("{} rejoined", body_name(keys_[i]));
}

std::size_t WorldServer::index_of(BodyKey key) const {
  return static_cast<std::size_t>(std::find(keys_.begin(), keys_.end(), key) - keys_.begin());
}

void WorldServer::report(nlohmann::json& j) const {
  const ServerCounters& c = counters_;
  j["world_overruns"] = c.overruns;
  j["world_pauses"] = c.pauses;
  j["late_commands"] = c.late_robot + c.late_depot;
  j["late_commands_of"] = {{"robots", c.late_robot}, {"depots", c.late_depot}};
  j["commands"] = c.commands;
  // Where a tick's time goes: the world's wake-up delay (real time), sending every Sense and
  // stepping the physics (the link adds each Command's arrival after its tick began).
  j["timing_ms"]["publish_senses"] = histogram_json(c.publish);
  j["timing_ms"]["step"] = histogram_json(c.step);
  if (options_.mode == transport::Mode::kRealtime)
    j["timing_ms"]["start_delay"] = histogram_json(c.start_delay);
  j["dead"] = c.dead;
  j["lapses_survived"] = lapses_.survived();
}

}  // namespace swarm::world
