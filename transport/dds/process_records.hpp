// Records a process hands its launcher: the world's clock as the run goes (one JSON object per
// line on --clock-fd), each body's and the rogue's counters as it leaves (one JSON object in
// its --counters file), and what a running process shows the live view (--live). Written and read
// by this code only: logs are for people, records for programs.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "transport/dds/links.hpp"

namespace swarm::transport::dds {

// The world's simulated clock, every few ticks: the launcher schedules faults on it and
// resolves robot-carrying from it.
struct ClockRecord {
  std::uint32_t tick = 0;
  std::vector<std::uint32_t> carrying;  // robots that carry a resource at `tick`, ascending
  bool operator==(const ClockRecord&) const = default;
};
std::string to_line(const ClockRecord& r);  // JSON, ending in a newline
// One line of to_line (without its newline); nothing for anything else.
std::optional<ClockRecord> clock_record(const std::string& line);

// Writes records down a pipe to the launcher without ever blocking: what the pipe does not take
// waits in order. A droppable record (a live frame) is dropped instead while others wait.
class RecordPipe {
 public:
  explicit RecordPipe(int fd);  // makes fd non-blocking; -1: a pipe that takes nothing
  // False: not queued (dropped, or the launcher closed its end).
  bool send(const std::string& line, bool droppable);

 private:
  void flush();
  int fd_;
  bool closed_ = false;
  std::string pending_;
};

// Reads ClockRecord lines off a non-blocking descriptor as they come; keeps the newest. Any
// other line (a live frame) goes to `other`, if set.
class ClockReader {
 public:
  explicit ClockReader(int fd, std::function<void(const std::string&)> other = {})
      : fd_(fd), other_(std::move(other)) {}
  void read();  // whatever has arrived; returns at once
  const ClockRecord& latest() const { return latest_; }
  int fd() const { return fd_; }
  void close();

 private:
  int fd_;
  std::function<void(const std::string&)> other_;
  std::string partial_;
  ClockRecord latest_;
};

// Messages of the tick protocol, per topic (probes: discovery hellos).
struct TopicCounts {
  std::uint64_t sense = 0, command = 0, pheromone = 0, depot_status = 0, pose = 0, probe = 0;
  bool operator==(const TopicCounts&) const = default;
  TopicCounts& operator+=(const TopicCounts& o);
};
nlohmann::json to_json(const TopicCounts& t);

// What a robot, a depot or the rogue counted, written as it leaves.
struct BodyCounters {
  std::string body;      // robot-3, depot-1, rogue
  Rejections rejected;   // samples it refused, by reason
  TopicCounts received;  // samples it accepted (Senses, radio messages addressed to it)
  TopicCounts published;
  std::uint64_t ticks_acted = 0;       // Senses it acted on
  std::uint64_t ticks_skipped = 0;     // real time: Senses a newer one overtook before it acted
  std::uint64_t sent = 0, rounds = 0;  // the rogue: messages and rounds it sent
  // The rogue: the swarm's readers its writers matched as it left (0: the swarm refused it, as
  // DDS Security's authentication and access control must).
  std::uint64_t matched_readers = 0;
  std::uint64_t samples_read = 0;      // the rogue: samples of the swarm's it received
  std::uint64_t denied_endpoints = 0;  // the rogue: readers and writers its permissions refused
  bool operator==(const BodyCounters&) const = default;
};
std::string to_json(const BodyCounters& c);
// {"forged": ..., "invalid": ..., "unknown": ..., "out_of_time": ..., "before_rebind": ...}
nlohmann::json rejections_json(const Rejections& r);
// Throws std::runtime_error naming what is wrong.
BodyCounters body_counters(const std::string& json);
// Writes `c` to `path` (nothing when path is empty); false when it cannot.
bool write_counters(const std::string& path, const BodyCounters& c);

// What a running process shows the live view: its traffic so far and, for a depot, its live
// pheromone waypoints. Rewritten at most twice a second in its --live file, renamed into place
// so that a reader never sees half of one.
struct LiveRecord {
  std::string process;            // world, robot-3, depot-1
  std::uint32_t tick = 0;         // the newest tick it acted on (the world: stepped)
  std::int64_t monotonic_ms = 0;  // when, on CLOCK_MONOTONIC: one clock for every process here
  TopicCounts received, published;
  std::vector<Waypoint> pheromones;
  bool operator==(const LiveRecord&) const = default;
};
std::string to_json(const LiveRecord& r);
// Throws std::runtime_error naming what is wrong.
LiveRecord live_record(const std::string& json);
// The record in `path`; nothing when there is none yet or it is not one.
std::optional<LiveRecord> read_live(const std::string& path);

// CLOCK_MONOTONIC in ms: the clock LiveRecord::monotonic_ms is on.
std::int64_t monotonic_ms();

// Writes a process's LiveRecord to its --live file, at most every `period`.
class LiveWriter {
 public:
  explicit LiveWriter(std::string path, std::chrono::milliseconds period = kPeriod);
  static constexpr std::chrono::milliseconds kPeriod{500};
  bool due() const;  // false when there is no file, or the period is not up
  // Stamps `r` with the time and writes it; false when the file cannot be written.
  bool write(LiveRecord r);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace swarm::transport::dds
