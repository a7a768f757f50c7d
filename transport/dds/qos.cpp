#include "transport/dds/qos.hpp"

namespace swarm::transport::dds {
namespace {

struct Row {
  TopicKind kind;
  TopicQos lockstep, realtime;
};

// reliable, transient local, depth, manual liveliness. Lock-step needs every sample once; in
// real time Sense, Command and DepotStatus are best effort, latest only: a lost one is replaced
// by the next (reliable statuses cost an ACKNACK from every robot for every status). The radio
// topics and Sense keep their last samples for late joiners, so that a discovery probe written
// once reaches every reader that matches later. Liveliness tokens stay reliable: best-effort
// ones lapsed under 10% loss (netns test), killing live bodies.
constexpr Row kTable[] = {
    {TopicKind::kSense, {true, true, 8, false}, {false, false, 1, false}},
    {TopicKind::kCommand, {true, false, 8, false}, {false, false, 1, false}},
    {TopicKind::kVisit, {true, true, 64, false}, {true, true, 64, false}},
    {TopicKind::kReply, {true, true, 64, false}, {true, true, 64, false}},
    {TopicKind::kDepotStatus, {true, true, 64, false}, {false, false, 1, false}},
    {TopicKind::kPose, {false, false, 1, false}, {false, false, 1, false}},  // telemetry
    {TopicKind::kClock, {true, true, 1, false}, {true, true, 1, false}},     // late joiners
    {TopicKind::kAlive, {true, false, 1, true}, {true, false, 1, true}},
};

}  // namespace

const char* topic_kind_name(TopicKind k) {
  switch (k) {
    case TopicKind::kSense:
      return "sense";
    case TopicKind::kCommand:
      return "command";
    case TopicKind::kVisit:
      return "visit";
    case TopicKind::kReply:
      return "reply";
    case TopicKind::kDepotStatus:
      return "depot_status";
    case TopicKind::kPose:
      return "pose";
    case TopicKind::kClock:
      return "clock";
    case TopicKind::kAlive:
      return "alive";
  }
  return "?";
}

TopicQos topic_qos(TopicKind kind, bool realtime) {
  for (const Row& r : kTable) {
    if (r.kind != kind) continue;
    TopicQos q = realtime ? r.realtime : r.lockstep;
    q.reader_keeps_all = !realtime && q.depth > 1;
    return q;
  }
  return {};
}

}  // namespace swarm::transport::dds
