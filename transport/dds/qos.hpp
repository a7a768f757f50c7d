// Every topic's QoS per mode: the one table both vendor ports read (docs/distributed.md,
// "Topics and QoS", says why each row is as it is). Vendor-neutral: each port translates a row
// into its own QoS objects and adds only what the table cannot say (repair timing, memory).
#pragma once

#include <cstdint>
#include <string>

namespace swarm::transport::dds {

enum class TopicKind : std::uint8_t {
  kSense,        // world -> one body (a topic per body)
  kCommand,      // bodies -> world
  kVisit,        // Pheromone, robot -> depots
  kReply,        // Pheromone, depot -> robots
  kDepotStatus,  // depot -> robots
  kPose,         // telemetry, 1 Hz
  kClock,        // the world's run phase
  kAlive,        // liveliness tokens, body -> world
};
inline constexpr TopicKind kTopicKinds[] = {
    TopicKind::kSense,       TopicKind::kCommand, TopicKind::kVisit, TopicKind::kReply,
    TopicKind::kDepotStatus, TopicKind::kPose,    TopicKind::kClock, TopicKind::kAlive};
const char* topic_kind_name(TopicKind k);

struct TopicQos {
  bool reliable = true;            // else best effort
  bool transient_local = false;    // late-joining readers get the last `depth` samples
  int depth = 1;                   // KEEP_LAST depth (writers; readers see keeps_all)
  bool manual_liveliness = false;  // asserted by each sample, lease from the scenario
  // Lock-step readers of more than one sample keep all, so that a flood under a body's key (a
  // rogue's) cannot push the body's own sample out of the instance's history before it is taken.
  bool reader_keeps_all = false;
  bool operator==(const TopicQos&) const = default;
};

// The row of `kind` in real time or in lock-step.
TopicQos topic_qos(TopicKind kind, bool realtime);

// What a port created, read back from the vendor's entity (Port::endpoints): tests hold it
// against the table.
struct EndpointQos {
  TopicKind kind = TopicKind::kSense;
  std::string topic;  // the DDS topic (the base topic of a filtered one)
  bool writer = false;
  TopicQos qos;  // reader_keeps_all: the reader's history is KEEP_ALL
};

}  // namespace swarm::transport::dds
