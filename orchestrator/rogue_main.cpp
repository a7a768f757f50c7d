// swarm-rogue: a hostile DDS participant for robustness tests. It joins a running swarm's
// domain and publishes, under every topic, forged messages (real bodies' ids from its own
// writers), invalid ones (NaN and infinite numbers, over-speed commands, unknown enums, huge
// lists), unknown ids, ticks from the past and the far future, and floods. World and depots
// must reject and count all of it; a lock-step run's result must not change.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <limits>
#include <thread>

#include "transport/dds/port.hpp"
#include "transport/dds/process_args.hpp"
#include "transport/dds/process_log.hpp"
#include "transport/dds/process_records.hpp"

using namespace swarm;
namespace dds = swarm::transport::dds;

namespace {
std::atomic<bool> g_stop{false};
}

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-rogue: a participant that sends garbage into a running swarm (robustness tests)"};
  auto args = dds::ProcessArgs::of(dds::Role::kRogue);
  args.add_to(app);
  CLI11_PARSE(app, argc, argv);
  const dds::Vendor vendor = args.vendor;
  const int domain = args.domain;
  const std::uint32_t robots = args.robots, depots = args.depots;
  const double seconds = args.seconds, rate = args.rate;
  std::signal(SIGTERM, [](int) { g_stop.store(true); });
  std::signal(SIGINT, [](int) { g_stop.store(true); });
  try {
    dds::start_log("rogue", args);
    dds::PortSpec spec;
    spec.vendor = vendor;
    spec.domain = domain;
    spec.name = "rogue";
    for (std::uint32_t i = 0; i < robots; ++i) spec.sense_writers.push_back(robot_key(i));
    for (std::uint32_t j = 0; j < depots; ++j) spec.sense_writers.push_back(depot_key(j));
    spec.write_commands = spec.write_visits = spec.write_replies = true;
    spec.write_depot_status = spec.write_clock = spec.write_alive = true;
    spec.read_clock = spec.read_pose = true;
    // The shortest lease matches every reader's requested one (an offered lease longer than the
    // requested is incompatible QoS, and the rogue would never be heard).
    spec.liveliness_lease =
        std::chrono::milliseconds(100);  // to stamp forgeries with the swarm's current tick
    auto port = dds::make_port(spec);
    dds::Arrivals in;
    std::uint32_t tick = 0;
    const double nan = std::numeric_limits<double>::quiet_NaN(),
                 inf = std::numeric_limits<double>::infinity();
    std::uint64_t sent = 0, round = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    const auto period = std::chrono::duration<double>(1.0 / std::max(1.0, rate));
    auto next = std::chrono::steady_clock::now();
    while (!g_stop && std::chrono::steady_clock::now() < end) {
      port->drain(in);
      for (const auto& c : in.clocks) tick = std::max(tick, c.tick);
      for (const auto& p : in.poses) tick = std::max(tick, p.tick);
      in.clear();
      const BodyKey robot = robot_key(static_cast<std::uint32_t>(round % robots));
      const BodyKey depot = depot_key(static_cast<std::uint32_t>(round % depots));
      const double bad = round % 2 ? nan : inf;
      // Commands: another robot's id, NaN, over-speed, unknown activity, unknown id, past and
      // future.
      Command c;
      c.body = robot;
      c.tick = tick + 1;
      c.linear_speed = 0.16;
      c.activity = Activity::kSearching;
      port->write(c);  // forged
      c.linear_speed = bad;
      port->write(c);  // invalid
      c.linear_speed = 50;
      c.angular_speed = -1e9;
      port->write(c);  // over-speed (from a foreign writer: forged)
      c.linear_speed = 0;
      c.angular_speed = 0;
      c.activity = static_cast<Activity>(200);
      port->write(c);  // unknown enum
      c.activity = Activity::kIdle;
      c.body = robot_key(robots + 1000);
      port->write(c);  // unknown id
      c.body = robot;
      c.tick = 0xFFFFFFF0u;
      port->write(c);  // far future
      c.tick = tick > 5000 ? tick - 5000 : 0;
      port->write(c);  // the past
      sent += 7;
      // Pheromone visits to depots and replies to robots under their peers' ids.
      Pheromone p;
      p.tick = tick;
      p.sender = robot;
      p.to = depot;
      p.kind = PheromoneKind::kVisit;
      p.request = true;
      p.waypoints.push_back({{1, 1}, 1.0, 3});
      port->write(p);  // forged visit
      p.waypoints[0].position = Vec2(bad, 0);
      port->write(p);  // NaN waypoint
      p.waypoints.assign(5000, Waypoint{{0, 0}, 0.5, 1});
      port->write(p);  // too long
      p.waypoints.clear();
      p.sender = robot_key(robots + 7);
      port->write(p);  // unknown sender
      p.sender = depot;
      p.to = robot;
      p.kind = PheromoneKind::kReply;
      p.waypoints.push_back({{2, 2}, 5.0, 1});  // strength above 1
      port->write(p);
      p.waypoints.clear();
      p.tick = 0xFFFFFF00u;
      port->write(p);  // far future reply
      sent += 6;
      // Depot status and Senses in the world's name, and a Clock that says the run is over.
      DepotStatus d;
      d.tick = tick;
      d.depot = depot;
      d.position = Vec2(bad, bad);
      port->write(d);
      d.position = Vec2(0, 0);
      port->write(d);  // forged
      Sense s;
      s.tick = tick + 1;
      s.body = robot;
      s.position = Vec2(0, 0);
      s.carrying = true;
      port->write(s);  // forged
      s.heading = bad;
      port->write(s);  // invalid
      s.heading = 0;
      s.body = depot;  // on the depot's own topic
      s.load = 1000000;
      port->write(s);
      Clock k{tick, 1e9, round % 2 ? RunPhase::kFinished : static_cast<RunPhase>(9)};
      port->write(k);
      // Liveliness tokens in a robot's name and an unknown one's: the rogue's lapse must kill
      // nobody.
      Pose token;
      token.tick = tick;
      token.body = robot;
      port->write_alive(token);
      token.body = robot_key(robots + 3);
      port->write_alive(token);
      sent += 8;
      // A flood now and then: 200 forged commands at once.
      if (round % 50 == 49) {
        c.tick = tick + 1;
        c.activity = Activity::kSearching;
        for (int n = 0; n < 200; ++n) port->write(c);
        sent += 200;
      }
      ++round;
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
    spdlog::info("sent {} messages in {} rounds", sent, round);
    dds::BodyCounters counters;
    counters.body = "rogue";
    counters.sent = sent;
    counters.rounds = round;
    if (!dds::write_counters(args.counters, counters))
      spdlog::error("cannot write {}", args.counters);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
