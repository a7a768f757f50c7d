// Names for keys and activities, used in logs, events and JSON.
#include "core/messages.hpp"

#include <algorithm>

namespace swarm {

std::string body_name(BodyKey k) {
  if (k == kBroadcast) return "all";
  return (is_depot(k) ? "depot-" : "robot-") + std::to_string(body_index(k));
}

std::vector<RadioSend> count_sends(const std::vector<Pheromone>& pheromones,
                                   const std::vector<DepotStatus>& status) {
  std::vector<RadioSend> out;
  auto slot = [&out](BodyKey to) -> RadioSend& {
    for (auto& s : out)
      if (s.to == to) return s;
    out.push_back({to, {0, 0}});
    return out.back();
  };
  for (const auto& p : pheromones) ++slot(p.to).counts[static_cast<int>(Topic::kPheromone)];
  if (!status.empty())
    slot(kBroadcast).counts[static_cast<int>(Topic::kDepotStatus)] +=
        static_cast<std::uint16_t>(status.size());
  std::sort(out.begin(), out.end(),
            [](const RadioSend& a, const RadioSend& b) { return a.to < b.to; });
  return out;
}

const char* activity_name(Activity a) {
  switch (a) {
    case Activity::kIdle:
      return "idle";
    case Activity::kDeparting:
      return "departing";
    case Activity::kSearching:
      return "searching";
    case Activity::kSurveying:
      return "surveying";
    case Activity::kReturning:
      return "returning";
    case Activity::kAtDepot:
      return "at_depot";
    case Activity::kAvoiding:
      return "avoiding";
  }
  return "?";
}

}  // namespace swarm
