// What the launcher makes of its processes' live records (transport/dds LiveRecord) for the live
// view: each process's messages a second, and the depots' pheromone waypoints as a view line.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "transport/dds/process_records.hpp"

namespace swarm::orchestrator {

// Messages a second a process sent and took in, over its last two records.
struct MessageRates {
  double sent = 0, received = 0;
};

class LiveRecords {
 public:
  // The newest record of process `name` (the same one again is ignored).
  void observe(const std::string& name, const transport::dds::LiveRecord& r);
  // Its rates at `now_ms` (CLOCK_MONOTONIC); 0 when its records stopped coming (a stopped or
  // dead process); nothing before its second record.
  std::optional<MessageRates> rates(const std::string& name, std::int64_t now_ms) const;
  // {"depot_pheromones": per depot [[x, y, strength], ...], "t", "s"}: each depot's newest
  // waypoints, none for a depot not `running`. Empty when it would say what the last one did.
  std::string pheromone_line(const std::vector<bool>& running, std::uint32_t tick, double hz);

 private:
  struct Seen {
    transport::dds::LiveRecord last, before;
    bool two = false;
  };
  std::map<std::string, Seen> seen_;
  std::string last_waypoints_;  // what the last pheromone line said
};

}  // namespace swarm::orchestrator
