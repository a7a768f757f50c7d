#include "world/frame.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace swarm::world {
namespace {

double mm(double v) {
  return std::round(v * 1000) / 1000;
}

nlohmann::json rect(const Rect& r) {
  return {mm(r.min_x), mm(r.min_y), mm(r.max_x), mm(r.max_y)};
}

const char* role_name(DepotRole r) {
  switch (r) {
    case DepotRole::kCentral:
      return "central";
    case DepotRole::kHub:
      return "hub";
    case DepotRole::kDelivery:
      return "delivery";
    default:
      return "zone";
  }
}

nlohmann::json robots(const World& w) {
  nlohmann::json out = nlohmann::json::array();
  for (std::uint32_t i = 0; i < w.robot_count(); ++i) {
    const RobotState r = w.robot_state(i);
    out.push_back({mm(r.position.x()), mm(r.position.y()), std::round(r.heading * 100) / 100,
                   activity_name(r.activity), r.carrying, r.alive});
  }
  return out;
}

nlohmann::json depots(const World& w) {
  nlohmann::json out = nlohmann::json::array();
  const auto n = static_cast<std::uint32_t>(w.layout().depots.size());
  for (std::uint32_t j = 0; j < n; ++j) {
    const Vec2 p = w.depot_position(j);
    out.push_back({mm(p.x()), mm(p.y()), w.depot_load(j), w.alive(w.robot_count() + j)});
  }
  return out;
}

}  // namespace

std::string scene_line(const World& w) {
  const Layout& l = w.layout();
  nlohmann::json j;
  j["scene"] = {{"algorithm", algorithm_name(w.scenario().algorithm())},
                {"hz", w.scenario().timing().tick_rate_hz()},
                {"duration_s", w.scenario().stop().duration_s()},
                {"robots", w.robot_count()},
                {"resources", w.resources().size()},
                {"arena", rect(l.arena)}};
  j["scene"]["obstacles"] = nlohmann::json::array();
  for (const Rect& r : l.obstacles) j["scene"]["obstacles"].push_back(rect(r));
  j["scene"]["depots"] = nlohmann::json::array();
  for (const DepotSite& d : l.depots)
    j["scene"]["depots"].push_back({{"radius", mm(d.radius)},
                                    {"role", role_name(d.role)},
                                    {"marker", mm(d.marker)},
                                    {"solid", d.solid},
                                    {"source", d.source},
                                    {"destination", d.destination}});
  return j.dump() + "\n";
}

// About 40 bytes a robot a frame: large swarms get fewer frames, so that a replay file stays near
// 50 kB a simulated second (ch. 6 Set II's 4,864 robots: a frame every 4 s).
std::uint32_t frame_period(const World& w) {
  const double hz = w.scenario().timing().tick_rate_hz();
  const double by_size = std::ceil(hz * 40.0 * static_cast<double>(w.robot_count()) / 50e3);
  return std::max<std::uint32_t>(
      {1, static_cast<std::uint32_t>(std::lround(hz / 10)), static_cast<std::uint32_t>(by_size)});
}

bool LivePace::due(const World& w, std::chrono::steady_clock::time_point now) {
  const std::uint64_t changes = w.metrics().deaths + w.metrics().rejoins;
  if (now - last_ < std::chrono::milliseconds(40) && changes == changes_) return false;
  last_ = now;
  changes_ = changes;
  return true;
}

bool timeline_event(const std::string& line) {
  std::istringstream in(line);
  std::string tick, kind;
  in >> tick >> kind;
  for (const char* k :
       {"delivery", "central_delivery", "death", "rejoin", "fault", "fault_drop", "start", "end"})
    if (kind == k) return true;
  return false;
}

namespace {

nlohmann::json pheromones_json(const std::vector<std::vector<Waypoint>>& depots) {
  nlohmann::json out = nlohmann::json::array();  // per depot: [x, y, strength]
  for (const auto& depot : depots) {
    nlohmann::json d = nlohmann::json::array();
    for (const Waypoint& p : depot)
      d.push_back({mm(p.position.x()), mm(p.position.y()), std::round(p.strength * 1000) / 1000});
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace

std::string FrameBuilder::frame(const World& w, bool full, std::int64_t wall_ms,
                                const FrameExtras& extras) {
  full = full || !started_;
  started_ = true;
  nlohmann::json j;
  j["t"] = w.tick();
  j["s"] = std::round(w.sim_time() * 1000) / 1000;
  if (wall_ms > 0) j["wall_ms"] = wall_ms;
  j["full"] = full;
  j["robots"] = robots(w);
  j["depots"] = depots(w);
  j["collected"] = w.metrics().resources_collected;
  if (extras.late != nullptr) j["late"] = *extras.late;
  if (extras.pheromones != nullptr) j["pheromones"] = pheromones_json(*extras.pheromones);
  const ResourceField& f = w.resources();
  on_ground_.resize(f.size(), 0);
  j["gone"] = nlohmann::json::array();
  j["new"] = nlohmann::json::array();
  for (std::uint32_t id = 0; id < f.size(); ++id) {
    const Resource r = f[id];
    const std::uint8_t now = r.state == ResourceState::kOnGround;
    if (now && (full || !on_ground_[id]))
      j["new"].push_back({id, mm(r.position.x()), mm(r.position.y())});
    if (!now && on_ground_[id] && !full) j["gone"].push_back(id);
    on_ground_[id] = now;
  }
  j["events"] = nlohmann::json::array();
  const auto& lines = w.events().lines();
  for (; events_seen_ < lines.size(); ++events_seen_)
    if (timeline_event(lines[events_seen_])) j["events"].push_back(lines[events_seen_]);
  if (extras.timeline != nullptr)
    for (; server_seen_ < extras.timeline->size(); ++server_seen_)
      j["events"].push_back((*extras.timeline)[server_seen_]);
  return j.dump() + "\n";
}

}  // namespace swarm::world
