#include "orchestrator/live_records.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/messages.hpp"

namespace swarm::orchestrator {
namespace {

namespace dds = transport::dds;

std::uint64_t total(const dds::TopicCounts& c) {
  return c.sense + c.command + c.pheromone + c.depot_status + c.pose + c.probe;
}

// A record older than this is a process that no longer writes: it sends nothing now.
constexpr std::int64_t kStaleMs = 3 * dds::LiveWriter::kPeriod.count();

double per_second(std::uint64_t now, std::uint64_t before, std::int64_t ms) {
  return now >= before ? 1000.0 * static_cast<double>(now - before) / static_cast<double>(ms)
                       : 0.0;  // restarted: its counts began again
}

double rounded(double v, double unit) {
  return std::round(v / unit) * unit;
}

}  // namespace

void LiveRecords::observe(const std::string& name, const dds::LiveRecord& r) {
  Seen& s = seen_[name];
  if (s.last.monotonic_ms == r.monotonic_ms && s.last.process == r.process) return;
  if (!s.last.process.empty()) {
    s.before = std::move(s.last);
    s.two = true;
  }
  s.last = r;
}

std::optional<MessageRates> LiveRecords::rates(const std::string& name, std::int64_t now_ms) const {
  const auto it = seen_.find(name);
  if (it == seen_.end() || !it->second.two) return std::nullopt;
  const Seen& s = it->second;
  const std::int64_t ms = s.last.monotonic_ms - s.before.monotonic_ms;
  if (ms <= 0 || now_ms - s.last.monotonic_ms > kStaleMs) return MessageRates{};
  return MessageRates{per_second(total(s.last.published), total(s.before.published), ms),
                      per_second(total(s.last.received), total(s.before.received), ms)};
}

std::string LiveRecords::pheromone_line(const std::vector<bool>& running, std::uint32_t tick,
                                        double hz) {
  nlohmann::json depots = nlohmann::json::array();
  for (std::size_t j = 0; j < running.size(); ++j) {
    nlohmann::json d = nlohmann::json::array();
    const auto it = seen_.find(body_name(depot_key(static_cast<std::uint32_t>(j))));
    if (running[j] && it != seen_.end())
      for (const Waypoint& p : it->second.last.pheromones)
        d.push_back({rounded(p.position.x(), 1e-3), rounded(p.position.y(), 1e-3),
                     rounded(p.strength, 1e-3)});
    depots.push_back(std::move(d));
  }
  std::string waypoints = depots.dump();
  if (waypoints == last_waypoints_) return "";
  last_waypoints_ = std::move(waypoints);
  return nlohmann::json{{"depot_pheromones", depots}, {"t", tick}, {"s", rounded(tick / hz, 1e-3)}}
      .dump();
}

}  // namespace swarm::orchestrator
