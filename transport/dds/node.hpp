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

template <class Logic>
NodeExit run_body(DdsBodyLink& link, Logic& logic, Mode mode, std::chrono::seconds ready_timeout,
                  BodyTicks& ticks) {
  struct State {
    Inbox inbox;
    Outbox outbox;
    std::uint32_t tick = 0;
    bool acted = false;
    BodyTicks ticks;
    std::atomic<bool> done{false};
  };
  auto st = std::make_shared<State>();
  auto reactor = std::make_shared<Reactor>([&link, &logic, mode, s = st.get()] {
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
    // Discovery needs the pump (probes); afterwards the DDS thread does the work and this
    // thread only watches for the end, so it wakes rarely.
    const auto running_wait = std::min(std::chrono::milliseconds(250), link.token_period());
    reactor->wait(link.phase() == RunPhase::kHello ? std::chrono::milliseconds(50) : running_wait);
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

// A robot's or depot's process around run_body: its counters go to the launcher as a record
// (--counters), and to its log for people.
template <class Logic>
NodeExit run_body_process(DdsBodyLink& link, Logic& logic, const ProcessArgs& args) {
  spdlog::info("{} over {}, {}, domain {}: waiting for the world", args.scenario,
               vendor_name(args.vendor), mode_name(args.mode), args.domain);
  BodyTicks ticks;
  const NodeExit exit =
      run_body(link, logic, args.mode, std::chrono::seconds(args.ready_timeout_s), ticks);
  const BodyCounters counters = body_counters(link, ticks);
  spdlog::info("leaving: {}; samples rejected: {}", node_exit_name(exit),
               rejections_json(counters.rejected).dump());
  if (!write_counters(args.counters, counters)) spdlog::error("cannot write {}", args.counters);
  return exit;
}

}  // namespace swarm::transport::dds
