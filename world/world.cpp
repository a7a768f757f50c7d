// The world's tick: arbitration, motion, contacts, relocalisation, conservation and metrics.
#include "world/world.hpp"

#include <algorithm>
#include <cmath>

#include "core/kmeans.hpp"
#include "core/proximity.hpp"
#include "world/placement.hpp"

namespace swarm::world {
namespace {

struct Near {
  double d2;
  std::uint32_t id;
  bool operator<(const Near& o) const { return d2 < o.d2 || (d2 == o.d2 && id < o.id); }
};

// The K smallest entries offered, kept sorted by insertion (K is small).
template <std::size_t K>
struct NearestK {
  Near v[K];
  std::size_t n = 0;
  void offer(const Near& x) {
    if (n == K && !(x < v[K - 1])) return;
    std::size_t i = n < K ? n++ : K - 1;
    while (i > 0 && x < v[i - 1]) {
      v[i] = v[i - 1];
      --i;
    }
    v[i] = x;
  }
  const Near* begin() const { return v; }
  const Near* end() const { return v + n; }
};

// A robot's nearest zones are found among candidates gathered within this distance of where
// they were last gathered (depots are static, so the candidates stay a superset).
constexpr double kBeaconSlack = 1.0;
// Obstacles share the neighbour ranking with robots, under ids from here.
constexpr std::uint32_t kObstacleBase = 0x80000000u;
}  // namespace

struct World::Robot {
  Vec2 position{0, 0};
  // Candidates for the nearest beacons: every depot within (k-th nearest + 2 slack) of the
  // anchor, so that within `slack` of it the k nearest are always among them.
  mutable std::vector<std::uint32_t> beacon_candidates;
  mutable Vec2 beacons_anchor{0, 0};
  mutable std::uint64_t beacons_epoch = 0;  // depot moves since the candidates were gathered
  double heading = 0;
  Vec2 odometry_error{0, 0};  // believed position minus true position
  bool in_zone = true;        // robots start at their zones
  bool carrying = false;
  std::uint32_t resource = 0;
  std::uint32_t density = 0;
  std::uint32_t goal_seq = 0;
  std::uint32_t heading_to = kNoDepot;  // the depot its commands say it returns to
  bool alive = true;
  Activity activity = Activity::kIdle;
  Rng noise;
  std::vector<Vec2> trail;
  explicit Robot(Rng r) : noise(r) {}
};

struct World::Depot {
  Vec2 position{0, 0};
  double radius = 0;
  std::uint32_t load = 0;  // resources held here now (delivered, not carried on to the centre)
  DepotRole role = DepotRole::kZone;
  bool open = true;   // takes robots' deliveries (closed while travelling to the central depot)
  bool final = true;  // resources arriving here are collected
  std::int32_t source = -1, destination = -1;  // delivery depots' route
  double capacity = 0, speed = 0;
  bool alive = true;
};

World::World(const Scenario& s, const Layout& layout, WorldOptions options)
    : scenario_(s),
      layout_(layout),
      options_(options),
      hz_(s.timing().tick_rate_hz()),
      max_ticks_(static_cast<std::uint32_t>(std::llround(s.stop().duration_s() * hz_))),
      field_(layout.arena,
             std::max({s.robots().density_radius_m(), s.robots().resource_sensing_radius_m(),
                       2 * s.resources().radius_m()})),
      physics_(layout.arena),
      robot_grid_(layout.arena, std::max(s.robots().collision_sensing_radius_m(), 0.05)),
      replenish_rng_(s.seed(), Stream::kReplenish, 0),
      resource_area_(resource_area(s, layout)),
      events_(options.keep_event_lines) {
  for (std::uint32_t i = 0; i < layout.robots.size(); ++i) {
    Robot r(Rng(s.seed(), Stream::kWorldNoise, i));
    r.position = layout.robots[i].position;
    r.heading = layout.robots[i].heading;
    robots_.push_back(std::move(r));
    keys_.push_back(robot_key(i));
    positions_.push_back(robots_.back().position);
    physics_.add_disc(robots_.back().position, s.robots().radius_m(), true);
  }
  depot_cell_ = std::max(1.0, std::sqrt(layout.arena.width() * layout.arena.height() /
                                        std::max<std::size_t>(1, layout.depots.size())));
  depot_grid_ = std::make_unique<CellGrid>(layout.arena, depot_cell_);
  for (std::uint32_t j = 0; j < layout.depots.size(); ++j) {
    const DepotSite& site = layout.depots[j];
    Depot d;
    d.position = site.position;
    d.radius = site.radius;
    d.role = site.role;
    d.final = site.final;
    d.source = site.source;
    d.destination = site.destination;
    d.capacity = site.capacity;
    d.speed = site.speed;
    depots_.push_back(d);
    keys_.push_back(depot_key(j));
    positions_.push_back(site.position);
    // Collection zones are floor areas robots drive over; delivery depots are robots.
    physics_.add_disc(site.position, site.radius, site.solid);
    if (site.solid) solid_depots_.push_back(j);
  }
  max_solid_radius_ = s.robots().radius_m();
  for (std::uint32_t j : solid_depots_)
    max_solid_radius_ = std::max(max_solid_radius_, depots_[j].radius);
  for (const Rect& o : layout.obstacles) physics_.add_box(o);
  add_proximity_bodies(s, layout);
  Rng placement(s.seed(), Stream::kPlacement, 0);
  for (const Vec2& p : place_resources(s, layout, placement)) field_.add(p);
  const auto alg = s.algorithm();
  global_ = alg == scenario::MPFA_GLOBAL_STATIC || alg == scenario::MPFA_GLOBAL_DYNAMIC;
  // validate() refuses traffic rules with ideal transport: only solid depots obey them.
  traffic_rules_ =
      (alg == scenario::MPFA_T || alg == scenario::MPFA_EXPLOSION) && s.transport().traffic_rules();
  if (global_) {
    // Global information (only these two algorithms): k-means++ then Lloyd on the true
    // positions; the static variant's zones start there, the dynamic one's move there.
    std::vector<Vec2> points;
    for (std::uint32_t id = 0; id < field_.size(); ++id) points.push_back(field_[id].position);
    Rng oracle(s.seed(), Stream::kOracle, 0);
    oracle_goals_ = kmeans_pp_lloyd(points, layout.zones, oracle);
    for (auto& g : oracle_goals_) g = layout.forage_area.clamp(g);
    if (alg == scenario::MPFA_GLOBAL_STATIC)
      for (std::uint32_t j = 0; j < layout.zones && j < oracle_goals_.size(); ++j)
        depots_[j].position = positions_[robots_.size() + j] = oracle_goals_[j];
  }
  rebuild_depot_grid();
  metrics_.resources_initial = metrics_.resources_placed = field_.size();
  metrics_.collected_per_zone.assign(depots_.size(), 0);
  target_collected_ = static_cast<std::uint32_t>(
      std::ceil(s.metrics().fraction() * metrics_.resources_initial - 1e-9));
  if (s.stop().collected_fraction() > 0)
    stop_collected_ = static_cast<std::uint32_t>(
        std::ceil(s.stop().collected_fraction() * metrics_.resources_initial - 1e-9));

  events_.add(0, "start", "algorithm=%s robots=%zu depots=%zu resources=%u seed=%llu",
              algorithm_name(s.algorithm()).c_str(), robots_.size(), depots_.size(), field_.size(),
              static_cast<unsigned long long>(s.seed()));
  for (std::uint32_t id = 0; id < field_.size(); ++id)
    events_.add(0, "place", "r%u %.6f %.6f", id, field_[id].position.x(), field_[id].position.y());
  rebuild_robot_grid();
  moving_ = moving_depots(s);
  contact_passes_ = std::max<std::uint32_t>(1, s.physics().contact_passes());
  if (max_ticks_ == 0) finished_ = true;
}

World::~World() = default;

void World::add_proximity_bodies(const Scenario& s, const Layout& layout) {
  for (const DepotSite& site : layout.depots)
    if (site.marker > 0) {
      physics_.add_post(site.position, site.marker);
      markers_.push_back({site.position, site.marker});
    }
  const auto rule = s.robots().collision_rule();
  proximity_ = rule == scenario::PROXIMITY || rule == scenario::IANT;
  if (!s.arena().sensed_walls()) return;
  const Rect& a = layout.arena;
  const double t = 0.05;  // the walls' thickness: only their inner faces can be met
  sensed_walls_ = {Rect{a.min_x - t, a.min_y - t, a.max_x + t, a.min_y},
                   Rect{a.min_x - t, a.max_y, a.max_x + t, a.max_y + t},
                   Rect{a.min_x - t, a.min_y, a.min_x, a.max_y},
                   Rect{a.max_x, a.min_y, a.max_x + t, a.max_y}};
}

void World::add_manifest(std::size_t index, Sense& out) const {
  // Senders within range of this body at the last tick, as both sides stood then: the same
  // positions and the same test as every Bus filter, so the counts are exactly what arrives.
  const BodyKey me = keys_[index];
  const double radius = scenario_.radio().communication_radius_m();
  for (const auto& s : last_sent_) {
    if (s.sender == me) continue;
    RadioCount c{s.sender, {0, 0}};
    for (const auto& send : s.sends) {
      if (send.to != me && send.to != kBroadcast) continue;
      for (int t = 0; t < kCountedTopics; ++t)
        if (receives(me, static_cast<Topic>(t))) c.counts[t] += send.counts[t];
    }
    if ((c.counts[0] || c.counts[1]) && within_range(s.from, last_radio_positions_[index], radius))
      out.manifest.push_back(c);
  }
}

void World::rebuild_depot_grid() {
  depot_grid_ = std::make_unique<CellGrid>(layout_.arena, depot_cell_);
  for (std::uint32_t j = 0; j < depots_.size(); ++j)
    if (depots_[j].role == DepotRole::kZone) depot_grid_->insert(j, depots_[j].position);
  zone_ids_.clear();
  for (std::uint32_t j = 0; j < depots_.size(); ++j)
    if (depots_[j].role == DepotRole::kZone) zone_ids_.push_back(j);
  ++depot_epoch_;
}

void World::sense(std::size_t index, Sense& out) const {
  out.tick = tick_;
  out.body = keys_[index];
  out.resources.clear();
  out.neighbors.clear();
  out.beacons.clear();
  out.proximity.clear();
  out.manifest.clear();
  if (options_.radio_manifests) add_manifest(index, out);
  if (index >= robots_.size()) return sense_depot(index - robots_.size(), out);
  const Robot& r = robots_[index];
  out.position = r.position + r.odometry_error;
  out.heading = r.heading;
  out.radio_position = r.position;
  out.carrying = r.carrying;
  out.carried_density = r.carrying ? r.density : 0;
  out.load = 0;
  out.has_oracle_goal = false;
  out.oracle_goal = Vec2(0, 0);
  // Each list keeps its nearest entries, ties broken by index, whatever the grid's cell order.
  if (r.activity == Activity::kSearching)
    add_resources(r, out);  // the sensor is on while searching
  add_robot_neighbors(static_cast<std::uint32_t>(index), out);
  if (proximity_) add_proximity(static_cast<std::uint32_t>(index), out);
  add_beacons(static_cast<std::uint32_t>(index), out);
}

void World::sense_depot(std::uint32_t j, Sense& out) const {
  const Depot& d = depots_[j];
  out.position = out.radio_position = d.position;
  out.heading = 0;
  out.carrying = false;
  out.carried_density = 0;
  out.load = d.load;
  out.has_oracle_goal = global_ && j < oracle_goals_.size();
  out.oracle_goal = out.has_oracle_goal ? oracle_goals_[j] : Vec2(0, 0);
  if (traffic_rules_ && d.role == DepotRole::kDelivery) add_neighbors(j, out);
}

void World::add_resources(const Robot& r, Sense& out) const {
  NearestK<decltype(out.resources)::capacity()> near;
  field_.for_each_within(r.position, scenario_.robots().resource_sensing_radius_m(),
                         [&](std::uint32_t id, double d2) {
                           near.offer({d2, id});
                         });
  for (const auto& n : near)
    out.resources.push_back({n.id, field_[n.id].position + r.odometry_error});
}

void World::add_robot_neighbors(std::uint32_t index, Sense& out) const {
  const Robot& r = robots_[index];
  NearestK<decltype(out.neighbors)::capacity()> near;
  const double rc = scenario_.robots().collision_sensing_radius_m();
  // Robots and solid delivery depots (ch. 6), which robots avoid alike.
  for_each_solid_within(r.position, index, [&](double d2, std::uint32_t j) {
    near.offer({d2, j});
  });
  // Obstacles are sensed like robots, at their nearest point (ch. 7 configuration 2).
  for (std::uint32_t k = 0; k < layout_.obstacles.size(); ++k) {
    const Vec2 q = layout_.obstacles[k].clamp(r.position);
    const double d2 = distance_sq(q, r.position);
    if (d2 <= rc * rc) near.offer({d2, kObstacleBase + k});
  }
  for (const auto& n : near) {
    const Vec2 at = n.id >= kObstacleBase
                        ? layout_.obstacles[n.id - kObstacleBase].clamp(r.position)
                        : grid_point(n.id);
    out.neighbors.push_back({at - r.position});
  }
}

void World::add_beacons(std::uint32_t index, Sense& out) const {
  const Robot& r = robots_[index];
  NearestK<decltype(out.beacons)::capacity()> near;
  if (layout_.robots[index].region_bound) {
    // ch. 6: a robot serves its region's zone and hears only its beacon.
    const std::uint32_t j = layout_.robots[index].home_depot;
    near.offer({distance_sq(depots_[j].position, r.position), j});
  } else if (zone_ids_.size() <= out.beacons.capacity()) {
    for (std::uint32_t j : zone_ids_) near.offer({distance_sq(depots_[j].position, r.position), j});
  } else {
    if (r.beacons_epoch != depot_epoch_ ||
        distance_sq(r.position, r.beacons_anchor) > kBeaconSlack * kBeaconSlack)
      refresh_beacon_candidates(r);
    for (std::uint32_t j : r.beacon_candidates)
      near.offer({distance_sq(depots_[j].position, r.position), j});
  }
  for (const auto& n : near) {
    const Depot& d = depots_[n.id];
    out.beacons.push_back({n.id, d.position + r.odometry_error, d.radius, d.open});
  }
}

void World::add_neighbors(std::uint32_t depot, Sense& out) const {
  // Traffic rules: a solid delivery depot senses robots and the other solid depots like a robot.
  const auto slot = std::lower_bound(solid_depots_.begin(), solid_depots_.end(), depot);
  if (slot == solid_depots_.end() || *slot != depot) return;
  const auto self = static_cast<std::uint32_t>(robots_.size() + (slot - solid_depots_.begin()));
  const Vec2 p = depots_[depot].position;
  NearestK<decltype(out.neighbors)::capacity()> near;
  for_each_solid_within(p, self, [&](double d2, std::uint32_t j) { near.offer({d2, j}); });
  for (const auto& n : near) out.neighbors.push_back({grid_point(n.id) - p});
}

void World::add_proximity(std::uint32_t index, Sense& out) const {
  // Each ray reads the nearest body it meets: robots, solid depots, markers, obstacles and, with
  // arena.sensed_walls, the walls (the chapter 5 arenas of the research code had none).
  const Robot& r = robots_[index];
  const double rim = scenario_.robots().radius_m();
  proximity::Ring ring(r.position, r.heading, rim);
  robot_grid_.for_each_near(r.position, ring.reach() + max_solid_radius_, [&](std::uint32_t j) {
    if (j == index) return;
    ring.disc(grid_point(j),
              j < robots_.size() ? rim : depots_[solid_depots_[j - robots_.size()]].radius);
  });
  for (const auto& m : markers_) ring.disc(m.centre, m.radius);
  for (const Rect& b : layout_.obstacles) ring.box(b);
  for (const Rect& b : sensed_walls_) ring.box(b);
  ring.read(out.proximity);
}

template <class Offer>
void World::for_each_solid_within(const Vec2& p, std::uint32_t self, Offer&& offer) const {
  const double rc = scenario_.robots().collision_sensing_radius_m();
  robot_grid_.for_each_near(p, rc, [&](std::uint32_t j) {
    if (j == self) return;
    const double d2 = distance_sq(grid_point(j), p);
    if (d2 <= rc * rc) offer(d2, j);
  });
}

void World::refresh_beacon_candidates(const Robot& r) const {
  const std::size_t k = Sense{}.beacons.capacity();
  const double span = std::max(layout_.arena.width(), layout_.arena.height());
  // Distance to the k-th nearest depot, by widening a grid search until it holds k.
  double kth = 0;
  for (double reach = depot_cell_;; reach *= 2) {
    std::vector<double> d2s;
    depot_grid_->for_each_near(r.position, reach, [&](std::uint32_t j) {
      const double d2 = distance_sq(depots_[j].position, r.position);
      if (d2 <= reach * reach) d2s.push_back(d2);
    });
    if (d2s.size() >= k || reach > 2 * span) {
      std::nth_element(d2s.begin(), d2s.begin() + std::min(k, d2s.size()) - 1, d2s.end());
      kth = std::sqrt(d2s[std::min(k, d2s.size()) - 1]);
      break;
    }
  }
  const double reach = kth + 2 * kBeaconSlack;
  r.beacon_candidates.clear();
  depot_grid_->for_each_near(r.position, reach, [&](std::uint32_t j) {
    if (distance_sq(depots_[j].position, r.position) <= reach * reach)
      r.beacon_candidates.push_back(j);
  });
  r.beacons_anchor = r.position;
  r.beacons_epoch = depot_epoch_;
}

void World::apply_robot(std::uint32_t i, const Command* cmd) {
  Robot& r = robots_[i];
  if (!accept(i, cmd)) {
    r.activity = Activity::kIdle;
    return;
  }
  if (cmd->goal_seq != r.goal_seq) {
    r.goal_seq = cmd->goal_seq;
    const double e = scenario_.noise().odometry_error();
    if (cmd->goal_remembered && e > 0) {
      // ch. 5.6.1: the error grows with the distance to the remembered place.
      const double sd = e * std::sqrt(distance_sq(cmd->goal, r.position + r.odometry_error));
      r.odometry_error += Vec2(r.noise.normal(0, sd), r.noise.normal(0, sd));
    }
  }
  if (cmd->pickup && !r.carrying) pick_up(i, cmd->resource);
  if (cmd->drop && r.carrying) drop(i);
  const auto& cfg = scenario_.robots();
  const double v = std::clamp(cmd->linear_speed, 0.0, cfg.forward_speed_mps());
  const double w =
      std::clamp(cmd->angular_speed, -cfg.rotation_speed_radps(), cfg.rotation_speed_radps());
  if (v != cmd->linear_speed || w != cmd->angular_speed) ++metrics_.commands_rejected;
  r.position += (v / hz_) * unit(r.heading);
  r.heading = wrap_angle(r.heading + w / hz_);
}

bool World::accept(std::uint32_t i, const Command* cmd) {
  Robot& r = robots_[i];
  if (cmd == nullptr) {
    ++metrics_.commands_missing;
    return false;
  }
  const bool finite = std::isfinite(cmd->linear_speed) && std::isfinite(cmd->angular_speed) &&
                      std::isfinite(cmd->goal.x()) && std::isfinite(cmd->goal.y());
  const int activity = static_cast<int>(cmd->activity);
  if (!finite || activity < 0 || activity >= kActivityCount) {
    ++metrics_.commands_rejected;
    return false;
  }
  r.activity = cmd->activity;
  metrics_.seconds_by_activity[activity] += 1.0 / hz_;
  const std::uint32_t heading_to = cmd->depot < depots_.size() ? cmd->depot : kNoDepot;
  if (cmd->depot != heading_to && cmd->depot != kNoDepot) ++metrics_.commands_rejected;
  if (heading_to != r.heading_to) {
    // The history the checker measures re-routing by (a depot's death to robots turning away).
    r.heading_to = heading_to;
    if (heading_to == kNoDepot)
      events_.add(tick_, "heading", "robot-%u none", i);
    else
      events_.add(tick_, "heading", "robot-%u depot-%u", i, heading_to);
  }
  return true;
}

void World::pick_up(std::uint32_t i, std::uint32_t id) {
  Robot& r = robots_[i];
  const auto& cfg = scenario_.robots();
  const bool ok = id < field_.size() && field_[id].state == ResourceState::kOnGround &&
                  within_range(field_[id].position, r.position, cfg.pickup_radius_m());
  if (!ok) {
    ++metrics_.pickups_refused;
    return;
  }
  const Vec2 where = field_[id].position;
  r.density = cfg.density_count() == scenario::AROUND_ROBOT
                  ? 1 + field_.count_within(r.position, cfg.density_radius_m(), id)
                  : field_.count_within(where, cfg.density_radius_m(), id);
  field_.pick_up(id, i);
  r.carrying = true;
  r.resource = id;
  events_.add(tick_, "pickup", "robot-%u r%u %.6f %.6f c=%u", i, id, where.x(), where.y(),
              r.density);
  if (scenario_.resources().replenish()) replenish();
}

void World::drop(std::uint32_t i) {
  Robot& r = robots_[i];
  std::optional<std::uint32_t> zone;
  std::optional<std::uint32_t> refused;
  for (std::uint32_t j : zone_ids_) {
    if (depots_[j].open && within_range(r.position, depots_[j].position, depots_[j].radius)) {
      if (!depots_[j].alive) {
        refused = j;  // a dead depot takes nothing; the robot keeps its load
        continue;
      }
      zone = j;
      break;
    }
  }
  if (refused && !zone) {
    ++metrics_.drops_refused;
    events_.add(tick_, "refused", "robot-%u r%u depot-%u", i, r.resource, *refused);
    return;
  }
  if (zone) {
    field_.deliver(r.resource, *zone);
    events_.add(tick_, "delivery", "robot-%u r%u depot-%u", i, r.resource, *zone);
    record_delivery(*zone);
  } else {
    field_.put_down(r.resource, r.position);
    events_.add(tick_, "drop", "robot-%u r%u %.6f %.6f", i, r.resource, r.position.x(),
                r.position.y());
  }
  r.carrying = false;
  r.density = 0;
}

bool World::apply_depot(std::uint32_t j, const Command* cmd) {
  Depot& d = depots_[j];
  if (cmd == nullptr) {
    ++metrics_.commands_missing;
    return false;
  }
  const bool finite = std::isfinite(cmd->linear_speed) && std::isfinite(cmd->goal.x()) &&
                      std::isfinite(cmd->goal.y());
  if (!finite) {
    ++metrics_.commands_rejected;
    return false;
  }
  if (d.role == DepotRole::kDelivery) {
    transfer(j, *cmd);
    return move_depot(d, *cmd, d.speed, true);
  }
  // In transit to or from the central depot (mpfa_central), a zone takes no deliveries.
  const bool transit =
      cmd->activity == Activity::kDeparting || cmd->activity == Activity::kReturning;
  const bool movable = moving_ && d.role == DepotRole::kZone;
  if (d.open == transit && movable) {
    d.open = !transit;
    events_.add(tick_, d.open ? "depot_open" : "depot_closed", "depot-%u load=%u", j, d.load);
  }
  if (cmd->drop && movable && d.load > 0) {
    // A full depot unloads at the central depot it stands in.
    for (std::uint32_t c = 0; c < depots_.size(); ++c) {
      if (depots_[c].role != DepotRole::kCentral ||
          !within_range(d.position, depots_[c].position, depots_[c].radius))
        continue;
      events_.add(tick_, "central_delivery", "depot-%u -> depot-%u n=%u", j, c, d.load);
      depots_[c].load += d.load;
      metrics_.central_deliveries += d.load;
      ++metrics_.central_trips;
      d.load = 0;
      break;
    }
  }
  const double vmax =
      transit ? scenario_.depots().transport_speed_mps() : scenario_.depots().speed_mps();
  return move_depot(d, *cmd, vmax, movable);
}

bool World::move_depot(Depot& d, const Command& cmd, double vmax, bool movable) {
  if (cmd.linear_speed <= 0) return false;
  if (!movable || cmd.linear_speed > vmax * (1 + 1e-9)) {
    ++metrics_.commands_rejected;
    if (!movable) return false;
  }
  const double step = std::min(cmd.linear_speed, vmax) / hz_;
  const Vec2 goal = layout_.forage_area.clamp(cmd.goal);
  const Vec2 to = goal - d.position;
  const double dist = to.norm();
  if (dist < 1e-12) return false;
  d.position = dist <= step ? goal : Vec2(d.position + (step / dist) * to);
  return true;
}

void World::transfer(std::uint32_t j, const Command& cmd) {
  // ch. 6: a delivery depot loads at its source zone and unloads at its destination, each
  // only while it is docked there (within reach of the zone's centre).
  Depot& d = depots_[j];
  if (cmd.pickup && d.load < d.capacity && d.source >= 0) {
    Depot& z = depots_[d.source];
    if (z.alive && z.load > 0 &&
        within_range(d.position, z.position, transport_reach(scenario_, z.radius))) {
      const auto n = static_cast<std::uint32_t>(std::min<double>(z.load, d.capacity - d.load));
      z.load -= n;
      d.load += n;
      events_.add(tick_, "load", "depot-%u <- depot-%d n=%u", j, d.source, n);
    }
  }
  if (cmd.drop && d.load > 0 && d.destination >= 0) {
    Depot& z = depots_[d.destination];
    if (z.alive && within_range(d.position, z.position, transport_reach(scenario_, z.radius))) {
      const std::uint32_t n = d.load;
      events_.add(tick_, "unload", "depot-%u -> depot-%d n=%u", j, d.destination, n);
      z.load += n;
      d.load = 0;
      ++metrics_.delivery_trips;
      if (z.final) collect(n);
    }
  }
}

void World::update_oracle() {
  // Global information: Lloyd on the resources still on the ground, from the current
  // centroids, so each zone keeps following its own cluster.
  std::vector<Vec2> points;
  for (std::uint32_t id = 0; id < field_.size(); ++id)
    if (field_[id].state == ResourceState::kOnGround) points.push_back(field_[id].position);
  if (points.empty()) return;
  oracle_goals_ = lloyd(points, oracle_goals_);
  for (auto& g : oracle_goals_) g = layout_.forage_area.clamp(g);
}

void World::record_delivery(std::uint32_t depot) {
  ++depots_[depot].load;
  ++metrics_.collected_per_zone[depot];
  if (depots_[depot].final) collect(1);
}

void World::collect(std::uint32_t n) {
  metrics_.resources_collected += n;
  const std::size_t minute = static_cast<std::size_t>(tick_ / (60.0 * hz_));
  if (metrics_.collected_per_minute.size() <= minute)
    metrics_.collected_per_minute.resize(minute + 1, 0);
  metrics_.collected_per_minute[minute] += n;
  if (!metrics_.time_to_fraction_s && metrics_.resources_collected >= target_collected_)
    metrics_.time_to_fraction_s = (tick_ + 1) / hz_;
}

void World::replenish() {
  // ch. 6: keep the density constant by placing a new resource at a random free spot.
  const double r = scenario_.resources().radius_m();
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Vec2 p(replenish_rng_.uniform(resource_area_.min_x, resource_area_.max_x),
                 replenish_rng_.uniform(resource_area_.min_y, resource_area_.max_y));
    bool clear = !field_.any_within(p, 2 * r);
    for (const auto& d : depots_)
      if (clear && distance_sq(p, d.position) < std::pow(d.radius + r, 2)) clear = false;
    for (const auto& o : layout_.obstacles)
      if (clear && o.inset(-4 * r).contains(p)) clear = false;
    if (!clear) continue;
    const std::uint32_t id = field_.add(p);
    ++metrics_.resources_placed;
    events_.add(tick_, "spawn", "r%u %.6f %.6f", id, p.x(), p.y());
    return;
  }
  events_.add(tick_, "spawn_failed");
}

void World::step(const std::vector<const Command*>& commands) {
  if (finished_) return;
  if (options_.radio_manifests) {
    last_sent_.clear();
    last_radio_positions_.resize(keys_.size());
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      const Vec2 at =
          i < robots_.size() ? robots_[i].position : depots_[i - robots_.size()].position;
      last_radio_positions_[i] = at;
      const Command* c = i < commands.size() ? commands[i] : nullptr;
      if (c != nullptr && !c->sends.empty()) last_sent_.push_back({keys_[i], at, c->sends});
    }
  }
  const std::uint32_t collected_before = metrics_.resources_collected;
  for (std::uint32_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i].alive)
      apply_robot(i, i < commands.size() ? commands[i] : nullptr);
    else
      robots_[i].activity = Activity::kIdle;
  }
  bool depots_moved = false;
  for (std::uint32_t j = 0; j < depots_.size(); ++j) {
    const std::size_t k = robots_.size() + j;
    if (depots_[j].alive && apply_depot(j, k < commands.size() ? commands[k] : nullptr)) {
      depots_moved = true;
      positions_[k] = depots_[j].position;
    }
  }
  if (depots_moved && moving_) rebuild_depot_grid();  // zones moved (delivery depots are not zones)
  if (scenario_.algorithm() == scenario::MPFA_GLOBAL_DYNAMIC &&
      metrics_.resources_collected != collected_before)
    update_oracle();

  for (std::size_t i = 0; i < robots_.size(); ++i) positions_[i] = robots_[i].position;
  // Further passes push apart what the first left overlapping (crowds of solid bodies).
  int overlaps = physics_.resolve(positions_);
  metrics_.contacts += overlaps;
  for (std::uint32_t pass = 1; pass < contact_passes_ && overlaps > 0; ++pass)
    overlaps = physics_.resolve(positions_);
  for (std::uint32_t j : solid_depots_) depots_[j].position = positions_[robots_.size() + j];
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    r.position = positions_[i];
    // Robots relocalise at a collection zone's beacon (ch. 7.7) as they enter it: an error
    // drawn for a trip that starts inside a zone must survive until the robot is back.
    if (!scenario_.noise().odometry_error()) continue;
    bool inside = false;
    for (std::uint32_t j : zone_ids_)
      if (within_range(r.position, depots_[j].position, depots_[j].radius)) inside = true;
    if (inside && !r.in_zone) r.odometry_error = Vec2(0, 0);
    r.in_zone = inside;
  }
  rebuild_robot_grid();

  const auto trail_every = std::max<std::uint32_t>(1, std::lround(options_.trail_period_s * hz_));
  if (options_.record_trails && tick_ % trail_every == 0)
    for (auto& r : robots_) r.trail.push_back(r.position);

  check_conservation();
  ++tick_;
  metrics_.ticks = tick_;
  metrics_.sim_seconds = tick_ / hz_;
  if (tick_ >= max_ticks_ ||
      (stop_collected_ > 0 && metrics_.resources_collected >= stop_collected_))
    finished_ = true;
}

void World::check_conservation() {
  // placed = on ground + carried + held + delivered, from the resources and from the robots.
  const ResourceCounts c = field_.recount();
  std::uint64_t carried_by_robots = 0;
  for (std::uint32_t i = 0; i < robots_.size(); ++i) {
    const Robot& r = robots_[i];
    if (!r.carrying) continue;
    ++carried_by_robots;
    const Resource res = field_[r.resource];
    if (res.state != ResourceState::kCarried || res.holder != i)
      throw InvariantViolation("tick " + std::to_string(tick_) + ": robot-" + std::to_string(i) +
                               " carries r" + std::to_string(r.resource) +
                               " but the resource is not carried by it");
  }
  std::uint64_t delivered = 0;  // held at zones, carried by depots, or at the centre
  for (const auto& d : depots_) delivered += d.load;
  if (c.total() != metrics_.resources_placed || c.carried != carried_by_robots ||
      c.delivered != delivered || metrics_.resources_collected > c.delivered)
    throw InvariantViolation(
        "tick " + std::to_string(tick_) + ": conservation failed: placed " +
        std::to_string(metrics_.resources_placed) + ", on ground " + std::to_string(c.on_ground) +
        ", carried " + std::to_string(c.carried) + " (robots say " +
        std::to_string(carried_by_robots) + "), held " + std::to_string(c.held) + ", delivered " +
        std::to_string(c.delivered) + " (depots say " + std::to_string(delivered) + ")");
}

void World::finish() {
  const ResourceCounts c = field_.recount();
  metrics_.resources_picked_up = static_cast<std::uint32_t>(
      metrics_.resources_placed - std::min<std::uint64_t>(c.on_ground, metrics_.resources_placed));
  metrics_.resources_lost =
      c.total() < metrics_.resources_placed ? metrics_.resources_placed - c.total() : 0;
  metrics_.resources_duplicated =
      c.total() > metrics_.resources_placed ? c.total() - metrics_.resources_placed : 0;
  std::uint64_t in_depots = 0;
  for (const auto& d : depots_) in_depots += d.load;
  events_.add(tick_, "end", "collected=%u placed=%u on_ground=%llu carried=%llu held=%llu",
              metrics_.resources_collected, metrics_.resources_placed,
              static_cast<unsigned long long>(c.on_ground),
              static_cast<unsigned long long>(c.carried),
              static_cast<unsigned long long>(in_depots - metrics_.resources_collected));
  metrics_.event_log_sha256 = events_.sha256();
  finished_ = true;
}

void World::set_alive(std::size_t index, bool alive, const char* why) {
  if (index >= keys_.size() || this->alive(index) == alive) return;
  const std::string name = body_name(keys_[index]);
  if (index < robots_.size()) {
    Robot& r = robots_[index];
    r.alive = alive;
    if (!alive && r.carrying) {
      // What a dead robot carried falls where it stood: on the ground, never lost.
      field_.put_down(r.resource, r.position);
      events_.add(tick_, "fault_drop", "robot-%zu r%u %.6f %.6f", index, r.resource, r.position.x(),
                  r.position.y());
      r.carrying = false;
      r.density = 0;
    }
    if (!alive && r.heading_to != kNoDepot) {
      r.heading_to = kNoDepot;
      events_.add(tick_, "heading", "robot-%zu none", index);
    }
    r.activity = Activity::kIdle;
  } else {
    Depot& d = depots_[index - robots_.size()];
    d.alive = alive;
  }
  ++(alive ? metrics_.rejoins : metrics_.deaths);
  events_.add(tick_, alive ? "rejoin" : "death", "%s %s", name.c_str(), why);
  check_conservation();
}

bool World::alive(std::size_t index) const {
  if (index < robots_.size()) return robots_[index].alive;
  return index < keys_.size() && depots_[index - robots_.size()].alive;
}

bool World::carrying(std::uint32_t robot) const {
  return robot < robots_.size() && robots_[robot].carrying;
}

void World::note(const char* kind, const std::string& text) {
  events_.add(tick_, kind, "%s", text.c_str());
}

std::size_t World::robot_count() const {
  return robots_.size();
}

Vec2 World::depot_position(std::uint32_t j) const {
  return depots_[j].position;
}

std::uint32_t World::depot_load(std::uint32_t j) const {
  return depots_[j].load;
}

// Where the robot grid put body j: a compact copy of the positions (16 bytes each rather than a
// whole Robot), which the neighbour queries of thousands of robots read at random.
Vec2 World::grid_point(std::uint32_t j) const {
  return grid_points_[j];
}

void World::rebuild_robot_grid() {
  grid_points_.assign(positions_.begin(), positions_.begin() + robots_.size());
  for (std::uint32_t j : solid_depots_) grid_points_.push_back(depots_[j].position);
  robot_grid_.rebuild(grid_points_);
}

std::vector<RobotView> World::robots() const {
  std::vector<RobotView> out;
  for (const auto& r : robots_) out.push_back({r.position, r.heading, r.carrying, r.trail});
  return out;
}

RobotState World::robot_state(std::uint32_t i) const {
  const Robot& r = robots_[i];
  return {r.position, r.heading, r.activity, r.carrying, r.alive};
}

}  // namespace swarm::world
