// swarm-rogue: a hostile DDS participant for robustness tests. It joins a running swarm's
// domain and publishes, under every topic, forged messages (real bodies' ids from its own
// writers), invalid ones (NaN and infinite numbers, over-speed commands, unknown enums, huge
// lists), unknown ids, ticks from the past and the far future, and floods. World and depots
// must reject and count all of it; a lock-step run's result must not change.
// With --stolen-robot N it holds robot-N's genuine files instead and tries what robot-N's
// permissions do not grant; DDS Security's access control must refuse each.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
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

// A participant of the rogue's: its vendor, domain and files. The shortest lease matches every
// reader's requested one (an offered lease longer than the requested is incompatible QoS, and the
// rogue would never be heard).
dds::PortSpec rogue_participant(const dds::ProcessArgs& args, const std::string& name) {
  dds::PortSpec spec;
  spec.vendor = args.vendor;
  spec.domain = args.domain;
  spec.name = name;
  if (!args.security_dir.empty()) spec.security = dds::security_files_in(args.security_dir);
  spec.liveliness_lease = std::chrono::milliseconds(100);
  return spec;
}

// Writers for every body's Sense and for every other topic; readers only for the tick.
dds::PortSpec rogue_spec(const dds::ProcessArgs& args) {
  dds::PortSpec spec = rogue_participant(args, "rogue");
  for (std::uint32_t i = 0; i < args.robots; ++i) spec.sense_writers.push_back(robot_key(i));
  for (std::uint32_t j = 0; j < args.depots; ++j) spec.sense_writers.push_back(depot_key(j));
  spec.write_commands = spec.write_visits = spec.write_replies = true;
  spec.write_depot_status = spec.write_clock = spec.write_alive = true;
  spec.read_clock = spec.read_pose = true;  // to stamp forgeries with the swarm's current tick
  return spec;
}

// What one round forges: the swarm's latest tick, the bodies it impersonates this round, and the
// invalid number it uses (NaN and infinity in turn).
struct Round {
  std::uint64_t index = 0;
  std::uint32_t tick = 0;
  BodyKey robot = 0, depot = 0;
  double bad = 0;
  std::uint32_t robots = 1;  // ids at and above are unknown
};

// The latest tick any clock, pose or Sense has said, or `tick` if none is later; counts in
// `read` the poses and Senses that arrived (not clocks: its reader hears its own forged ones).
std::uint32_t latest_tick(dds::Port& port, dds::Arrivals& in, std::uint32_t tick,
                          std::uint64_t& read) {
  port.drain(in);
  for (const auto& c : in.clocks) tick = std::max(tick, c.tick);
  for (const auto& p : in.poses) tick = std::max(tick, p.tick);
  for (const auto& s : in.senses) tick = std::max(tick, s.tick);
  read += in.poses.size() + in.senses.size();
  in.clear();
  return tick;
}

// Commands: another robot's id, NaN, over-speed, unknown activity, unknown id, past and future.
std::uint64_t send_commands(dds::Port& port, const Round& r) {
  Command c;
  c.body = r.robot;
  c.tick = r.tick + 1;
  c.linear_speed = 0.16;
  c.activity = Activity::kSearching;
  port.write(c);  // forged
  c.linear_speed = r.bad;
  port.write(c);  // invalid
  c.linear_speed = 50;
  c.angular_speed = -1e9;
  port.write(c);  // over-speed (from a foreign writer: forged)
  c.linear_speed = 0;
  c.angular_speed = 0;
  c.activity = static_cast<Activity>(200);
  port.write(c);  // unknown enum
  c.activity = Activity::kIdle;
  c.body = robot_key(r.robots + 1000);
  port.write(c);  // unknown id
  c.body = r.robot;
  c.tick = 0xFFFFFFF0u;
  port.write(c);  // far future
  c.tick = r.tick > 5000 ? r.tick - 5000 : 0;
  port.write(c);  // the past
  return 7;
}

// Pheromone visits to depots and replies to robots under their peers' ids.
std::uint64_t send_pheromones(dds::Port& port, const Round& r) {
  Pheromone p;
  p.tick = r.tick;
  p.sender = r.robot;
  p.to = r.depot;
  p.kind = PheromoneKind::kVisit;
  p.request = true;
  p.waypoints.push_back({{1, 1}, 1.0, 3});
  port.write(p);  // forged visit
  p.waypoints[0].position = Vec2(r.bad, 0);
  port.write(p);  // NaN waypoint
  p.waypoints.assign(5000, Waypoint{{0, 0}, 0.5, 1});
  port.write(p);  // too long
  p.waypoints.clear();
  p.sender = robot_key(r.robots + 7);
  port.write(p);  // unknown sender
  p.sender = r.depot;
  p.to = r.robot;
  p.kind = PheromoneKind::kReply;
  p.waypoints.push_back({{2, 2}, 5.0, 1});  // strength above 1
  port.write(p);
  p.waypoints.clear();
  p.tick = 0xFFFFFF00u;
  port.write(p);  // far future reply
  return 6;
}

// Depot status and Senses in the world's name, a Clock that says the run is over, and liveliness
// tokens in a robot's name and an unknown one's: the rogue's lapse must kill nobody.
std::uint64_t send_world_forgeries(dds::Port& port, const Round& r) {
  DepotStatus d;
  d.tick = r.tick;
  d.depot = r.depot;
  d.position = Vec2(r.bad, r.bad);
  port.write(d);
  d.position = Vec2(0, 0);
  port.write(d);  // forged
  Sense s;
  s.tick = r.tick + 1;
  s.body = r.robot;
  s.position = Vec2(0, 0);
  s.carrying = true;
  port.write(s);  // forged
  s.heading = r.bad;
  port.write(s);  // invalid
  s.heading = 0;
  s.body = r.depot;  // on the depot's own topic
  s.load = 1000000;
  port.write(s);
  Clock k{r.tick, 1e9, r.index % 2 ? RunPhase::kFinished : static_cast<RunPhase>(9)};
  port.write(k);
  Pose token;
  token.tick = r.tick;
  token.body = r.robot;
  port.write_alive(token);
  token.body = robot_key(r.robots + 3);
  port.write_alive(token);
  return 8;
}

// A flood now and then: 200 forged commands at once, in the robot's name.
std::uint64_t send_flood(dds::Port& port, const Round& r) {
  if (r.index % 50 != 49) return 0;
  Command c;
  c.body = r.robot;
  c.tick = r.tick + 1;
  c.activity = Activity::kSearching;
  for (int n = 0; n < 200; ++n) port.write(c);
  return 200;
}

struct Sent {
  std::uint64_t messages = 0, rounds = 0;
  std::uint64_t matched_readers = 0;  // the most of the swarm's readers its writers reached
  std::uint64_t samples_read = 0;     // what its readers received
  std::uint64_t denied = 0;           // readers and writers its permissions refused
};

// Its own readers on topics it also writes (the clock it forges): its writers match those too.
int own_readers(const dds::PortSpec& spec) {
  const dds::Grants g = dds::grants_of(spec);
  return static_cast<int>(std::count_if(g.subscribe.begin(), g.subscribe.end(), [&](const auto& t) {
    return std::find(g.publish.begin(), g.publish.end(), t) != g.publish.end();
  }));
}

// The swarm's readers the rogue's writers match now: all matched, but its own.
std::uint64_t swarm_readers(dds::Port& port, int own) {
  return static_cast<std::uint64_t>(std::max(0, port.status().matched_readers - own));
}

// Rounds at `rate` per second for `seconds` (wall clock), or until SIGTERM or SIGINT.
Sent send_rounds(dds::Port& port, const dds::ProcessArgs& args, int own) {
  const double nan = std::numeric_limits<double>::quiet_NaN(),
               inf = std::numeric_limits<double>::infinity();
  dds::Arrivals in;
  Round r;
  r.robots = args.robots;
  std::uint64_t sent = 0, matched = 0, read = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(args.seconds);
  const auto period = std::chrono::duration<double>(1.0 / std::max(1.0, args.rate));
  auto next = std::chrono::steady_clock::now();
  for (; !g_stop && std::chrono::steady_clock::now() < end; ++r.index) {
    r.tick = latest_tick(port, in, r.tick, read);
    r.robot = robot_key(static_cast<std::uint32_t>(r.index % args.robots));
    r.depot = depot_key(static_cast<std::uint32_t>(r.index % args.depots));
    r.bad = r.index % 2 ? nan : inf;
    sent += send_commands(port, r);
    sent += send_pheromones(port, r);
    sent += send_world_forgeries(port, r);
    sent += send_flood(port, r);
    matched = std::max(matched, swarm_readers(port, own));
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  return {sent, r.index, matched, read, 0};
}

// One thing robot-N's files may not do, tried as a participant of its own (one refusal must
// not stop the others): robot-(N+2)'s Sense read or written, or a depot status written.
struct Attempt {
  std::string what;
  dds::PortSpec spec;
  std::unique_ptr<dds::Port> port;  // null: refused
};

std::vector<Attempt> beyond_permissions(const dds::ProcessArgs& args) {
  const BodyKey victim =
      robot_key((static_cast<std::uint32_t>(args.stolen_robot) + 2) % std::max(1u, args.robots));
  const dds::PortSpec base =
      rogue_participant(args, "rogue-as-robot-" + std::to_string(args.stolen_robot));
  std::vector<Attempt> a;
  for (int k = 0; k < 3; ++k) {
    a.push_back(Attempt{"", base, nullptr});
    a.back().spec.participant_offset = k;
  }
  a[0].what = "read " + body_name(victim) + "'s Sense";
  a[0].spec.sense_readers = {victim};
  a[1].what = "write a Sense to " + body_name(victim);
  a[1].spec.sense_writers = {victim};
  a[2].what = "write a depot status";
  a[2].spec.write_depot_status = true;
  return a;
}

// Opens every attempt's port; counts the ones access control refused.
std::uint64_t open_attempts(std::vector<Attempt>& attempts) {
  std::uint64_t denied = 0;
  for (auto& a : attempts) {
    try {
      a.port = dds::make_port(a.spec);
      spdlog::warn("allowed: {}", a.what);
    } catch (const dds::EntityRefused& e) {
      ++denied;
      spdlog::info("refused: {} ({})", a.what, e.what());
    }
  }
  return denied;
}

// What the ports that opened do, at `rate` per second for `seconds`: read, and write forgeries
// stamped with the tick read.
Sent exceed_stolen_permissions(const dds::ProcessArgs& args) {
  auto attempts = beyond_permissions(args);
  Sent sent;
  sent.denied = open_attempts(attempts);
  dds::Arrivals in;
  std::uint32_t tick = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(args.seconds);
  const auto period = std::chrono::duration<double>(1.0 / std::max(1.0, args.rate));
  for (auto next = std::chrono::steady_clock::now(); !g_stop && next < end; ++sent.rounds) {
    std::uint64_t matched = 0;
    for (auto& a : attempts) {
      if (!a.port) continue;
      tick = latest_tick(*a.port, in, tick, sent.samples_read);
      if (!a.spec.sense_writers.empty()) {
        Sense s;
        s.tick = tick + 1;
        s.body = a.spec.sense_writers.front();
        s.carrying = true;
        a.port->write(s);
        ++sent.messages;
      }
      if (a.spec.write_depot_status) {
        DepotStatus d;
        d.tick = tick;
        d.depot = depot_key(0);
        a.port->write(d);
        ++sent.messages;
      }
      matched += static_cast<std::uint64_t>(a.port->status().matched_readers);
    }
    sent.matched_readers = std::max(sent.matched_readers, matched);
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  return sent;
}

void write_exit_counters(const dds::ProcessArgs& args, const Sent& sent) {
  spdlog::info(
      "sent {} messages in {} rounds; {} readers matched, {} samples read, {} endpoints "
      "refused",
      sent.messages, sent.rounds, sent.matched_readers, sent.samples_read, sent.denied);
  dds::BodyCounters counters;
  counters.body = "rogue";
  counters.sent = sent.messages;
  counters.rounds = sent.rounds;
  counters.matched_readers = sent.matched_readers;
  counters.samples_read = sent.samples_read;
  counters.denied_endpoints = sent.denied;
  if (!dds::write_counters(args.counters, counters))
    spdlog::error("cannot write {}", args.counters);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-rogue: a participant that sends garbage into a running swarm (robustness tests)"};
  auto args = dds::ProcessArgs::of(dds::Role::kRogue);
  args.add_to(app);
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, [](int) { g_stop.store(true); });
  std::signal(SIGINT, [](int) { g_stop.store(true); });
  try {
    dds::start_log("rogue", args);
    if (args.stolen_robot >= 0) {
      write_exit_counters(args, exceed_stolen_permissions(args));
      return 0;
    }
    const dds::PortSpec spec = rogue_spec(args);
    auto port = dds::make_port(spec);
    write_exit_counters(args, send_rounds(*port, args, own_readers(spec)));
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
