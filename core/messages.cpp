// Names for keys and activities, used in logs, events and JSON.
#include "core/messages.hpp"

namespace swarm {

std::string body_name(BodyKey k) {
  if (k == kBroadcast) return "all";
  return (is_depot(k) ? "depot-" : "robot-") + std::to_string(body_index(k));
}

const char* activity_name(Activity a) {
  switch (a) {
    case Activity::kIdle: return "idle";
    case Activity::kDeparting: return "departing";
    case Activity::kSearching: return "searching";
    case Activity::kSurveying: return "surveying";
    case Activity::kReturning: return "returning";
    case Activity::kAtDepot: return "at_depot";
    case Activity::kAvoiding: return "avoiding";
  }
  return "?";
}

}  // namespace swarm
