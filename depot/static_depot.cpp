// Static depot: deposits first, then replies, each in (sender, seq) order as the inbox gives.
#include "depot/static_depot.hpp"

#include <algorithm>
#include <cmath>

#include "core/params.hpp"

namespace swarm::depot {

DepotConfig depot_config(const Scenario& s, double radius) {
  DepotConfig c;
  c.tick_rate_hz = s.timing().tick_rate_hz();
  c.decay_rate = foraging_params(s).lambda_pd;
  c.status_period_ticks = std::max<std::uint32_t>(
      1,
      static_cast<std::uint32_t>(std::lround(s.radio().depot_status_period_s() * c.tick_rate_hz)));
  c.radius = radius;
  c.depot_news = s.radio().depot_news();
  return c;
}

StaticDepot::StaticDepot(std::uint32_t index, const DepotConfig& config)
    : index_(index), config_(config), store_(config.decay_rate), news_(config.depots) {
  // 13 is odd, so consecutive depots take distinct phases of any power-of-two period.
  if (config_.staggered_status) next_status_ = (index * 13) % config_.status_period_ticks;
}

bool StaticDepot::status_due(std::uint32_t tick) {
  const std::uint32_t period = config_.status_period_ticks;
  if (!config_.staggered_status) return tick % period == 0;
  if (tick < next_status_) return false;
  next_status_ += (tick - next_status_) / period * period + period;  // same phase, after `tick`
  return true;
}

void StaticDepot::tell_news(std::uint32_t tick, std::vector<DepotNews>& out) {
  if (!config_.depot_news) return;
  news_.alive(index_, tick);  // whatever a visitor said of this depot, it lives now
  news_.news(out);
}

Command StaticDepot::step(const Sense& s, const Inbox& in, Outbox& out) {
  const double now = s.tick / config_.tick_rate_hz;
  store_.evaporate(now);
  const BodyKey me = depot_key(index_);
  for (const auto& p : in.pheromones) {
    if (p.kind != PheromoneKind::kVisit || p.to != me) continue;
    if (config_.depot_news) news_.merge(p.news);
    for (const auto& w : p.waypoints) {
      store_.add(w.position, w.density, p.tick / config_.tick_rate_hz);
      ++deposits_;
    }
  }
  for (const auto& p : in.pheromones) {
    if (p.kind != PheromoneKind::kVisit || p.to != me || !p.request) continue;
    Pheromone reply;
    reply.kind = PheromoneKind::kReply;
    reply.to = p.sender;
    store_.live(now, reply.waypoints);
    tell_news(s.tick, reply.news);
    out.pheromones.push_back(std::move(reply));
    ++replies_;
  }
  if (status_due(s.tick)) {
    DepotStatus st;
    st.position = s.position;
    st.radius = config_.radius;
    st.load = s.load;
    st.waypoints = static_cast<std::uint32_t>(store_.size());
    tell_news(s.tick, st.news);
    out.depot_status.push_back(st);
  }
  Command cmd;  // a static zone does not move
  cmd.activity = Activity::kIdle;
  return cmd;
}

}  // namespace swarm::depot
