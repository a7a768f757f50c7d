// What every body process does around its logic: discovery, then one step per tick (lock-step:
// every tick, in order; real time: the newest Sense), until the world says the run is over.
#pragma once

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>

#include "core/scenario.hpp"
#include "transport/dds/links.hpp"
#include "transport/dds/node_exit.hpp"
#include "transport/dds/process_args.hpp"
#include "transport/dds/process_log.hpp"
#include "transport/dds/process_records.hpp"
#include "transport/reactor.hpp"

namespace swarm::transport::dds {

// Set by SIGINT / SIGTERM: processes leave their loops and delete their participants, so a
// stopped run leaves no DDS state behind.
inline std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}
inline void install_stop_handler() {
  auto handler = +[](int) { stop_requested().store(true); };
  std::signal(SIGINT, handler);
  std::signal(SIGTERM, handler);
}

using transport::Reactor;  // transport/reactor.hpp

// Steps run on the DDS receive thread as soon as a tick's inputs are complete (no thread
// switch per tick); the main thread pumps discovery probes and watches for the end.
// The ticks a body acted on, and (real time) the Senses it never acted on because a newer one
// had arrived: its late ticks.
struct BodyTicks {
  std::uint64_t acted = 0, skipped = 0;
};

// `live(tick)`, if set, runs after the steps on the same thread (it may read the logic), with
// the newest tick acted on.
template <class Logic>
NodeExit run_body(DdsBodyLink& link, Logic& logic, Mode mode, std::chrono::seconds ready_timeout,
                  BodyTicks& ticks, std::function<void(std::uint32_t tick)> live = {}) {
  struct State {
    Inbox inbox;
    Outbox outbox;
    std::uint32_t tick = 0;
    bool acted = false;
    BodyTicks ticks;
    std::atomic<bool> done{false};
  };
  auto st = std::make_shared<State>();
  auto reactor = std::make_shared<Reactor>([&link, &logic, mode, s = st.get(), live] {
    link.poll();
    if (link.phase() == RunPhase::kHello) return false;
    while (true) {
      if (mode == Mode::kLockstep) {
        if (!step_body(link, logic, s->tick, s->inbox, s->outbox)) break;
        set_log_tick(s->tick);
        ++s->tick;
        ++s->ticks.acted;
      } else {
        auto newest = link.newest_sense();
        if (!newest || (s->acted && *newest <= s->tick)) break;
        if (!step_body(link, logic, *newest, s->inbox, s->outbox)) break;
        if (s->acted) s->ticks.skipped += *newest - s->tick - 1;
        ++s->ticks.acted;
        s->tick = *newest;
        set_log_tick(s->tick);
        s->acted = true;
      }
    }
    if (live && s->ticks.acted > 0) live(mode == Mode::kLockstep ? s->tick - 1 : s->tick);
    if (link.phase() == RunPhase::kFinished) s->done = true;
    return s->done.load();
  });
  link.on_data([reactor, st] { reactor->on_data(); });  // keeps both alive while in flight
  const auto deadline = std::chrono::steady_clock::now() + ready_timeout;
  NodeExit result = NodeExit::kDone;
  while (!st->done) {
    if (stop_requested()) {
      result = NodeExit::kStopped;
      break;
    }
    if (link.phase() == RunPhase::kHello && std::chrono::steady_clock::now() > deadline) {
      result = NodeExit::kNoWorld;
      break;
    }
    reactor->work();
    // Discovery needs the pump (probes) when one is due: 400 robots polling every 50 ms woke
    // 20,000 times a second. Afterwards the DDS thread does the work and this thread only
    // watches for the end, so it wakes rarely. Read under the lock the DDS thread works with.
    auto nap =
        std::min<std::chrono::microseconds>(std::chrono::milliseconds(250), link.token_period());
    {
      std::lock_guard<std::mutex> lock(reactor->work_mutex());
      if (link.phase() == RunPhase::kHello) nap = link.until_due(nap);
    }
    reactor->wait(nap);
  }
  reactor->close();
  link.on_data(nullptr);
  ticks = st->ticks;
  return result;
}

// What a body's link and loop counted, as the record the launcher sums.
inline BodyCounters body_counters(const DdsBodyLink& link, const BodyTicks& ticks) {
  const LinkStats& st = link.stats();
  BodyCounters c;
  c.body = body_name(link.key());
  c.rejected = st.rejected;
  c.received.sense = st.senses;
  c.received.pheromone = st.pheromones;
  c.received.depot_status = st.depot_status;
  c.published.command = st.commands;
  c.published.pheromone = st.pheromones_out;
  c.published.depot_status = st.depot_status_out;
  c.published.pose = st.poses_out;
  c.published.probe = st.probes;
  c.ticks_acted = ticks.acted;
  c.ticks_skipped = ticks.skipped;
  return c;
}

// A depot's live pheromone waypoints at a tick, for its live record.
using LivePheromones = std::function<std::vector<Waypoint>(std::uint32_t tick)>;

// What a body shows the live view (LiveRecord): its traffic so far, a depot's waypoints.
inline LiveRecord live_record(const DdsBodyLink& link, std::uint32_t tick,
                              const LivePheromones& pheromones) {
  const BodyCounters c = body_counters(link, {});
  LiveRecord r;
  r.process = c.body;
  r.tick = tick;
  r.received = c.received;
  r.published = c.published;
  if (pheromones) r.pheromones = pheromones(tick);
  return r;
}

// A robot's or depot's process around run_body: its counters go to the launcher as a record
// (--counters), and to its log for people; with --live, its live record as it runs.
template <class Logic>
NodeExit run_body_process(DdsBodyLink& link, Logic& logic, const ProcessArgs& args,
                          LivePheromones pheromones = {}) {
  spdlog::info("{} over {}, {}, domain {}: waiting for the world", args.scenario,
               vendor_name(args.vendor), mode_name(args.mode), args.domain);
  BodyTicks ticks;
  std::function<void(std::uint32_t)> live;
  if (!args.live.empty())
    live = [&link, writer = std::make_shared<LiveWriter>(args.live), pheromones](std::uint32_t t) {
      if (writer->due() && !writer->write(live_record(link, t, pheromones)))
        spdlog::warn("cannot write {}", writer->path());
    };
  const NodeExit exit =
      run_body(link, logic, args.mode, std::chrono::seconds(args.ready_timeout_s), ticks, live);
  const BodyCounters counters = body_counters(link, ticks);
  spdlog::info("leaving: {}; samples rejected: {}", node_exit_name(exit),
               rejections_json(counters.rejected).dump());
  if (!write_counters(args.counters, counters)) spdlog::error("cannot write {}", args.counters);
  return exit;
}

}  // namespace swarm::transport::dds
