// One DDS participant seen through plain structs: the seam between the vendor backends
// (fast_port.cpp, cyclone_port.cpp) and the vendor-neutral links built on top (dds_links).
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/messages.hpp"
#include "transport/dds/qos.hpp"
#include "transport/dds/security.hpp"
#include "transport/dds/vendor.hpp"

namespace swarm::transport::dds {

const char* vendor_name(Vendor v);
bool parse_vendor(const std::string& name, Vendor& out);

// Topic names: one Sense topic per body (directed, so no reader sees another body's Sense),
// one topic per other message type. Type names are "swarmdds::<Struct>" for both vendors.
std::string sense_topic(BodyKey body);
// Every topic name built from parts: `base` + "_" + `part`, with each character a DDS topic name
// does not allow (anything but letters, digits and '_': the '-' of "robot-3") made '_'.
std::string topic_name(const std::string& base, const std::string& part);
inline constexpr const char* kCommandTopic = "swarm_command";
// Pheromone messages travel on two directed topics, so that a robot's visit reaches depots only
// and a depot's reply robots only (one shared topic would match every writer with every reader).
inline constexpr const char* kVisitTopic = "swarm_pheromone_visit";
inline constexpr const char* kReplyTopic = "swarm_pheromone_reply";
inline constexpr const char* kDepotStatusTopic = "swarm_depot_status";
inline constexpr const char* kPoseTopic = "swarm_pose";
inline constexpr const char* kClockTopic = "swarm_clock";
// A body's liveliness token (type Pose: its key), written every quarter lease: the world takes
// a body for dead when its lease lapses. Commands carry no liveliness, because a writer or
// reader with a finite lease re-arms a timer at every sample (Fast DDS: an event-thread wake).
inline constexpr const char* kAliveTopic = "swarm_alive";

// Which endpoints a participant has. The world writes every body's Sense and reads Commands;
// a body reads its own Sense and writes its Command, and takes part in the radio topics.
struct PortSpec {
  Vendor vendor = Vendor::kCyclone;
  int domain = 0;
  std::string name;                    // participant name, e.g. "robot-3"
  std::vector<BodyKey> sense_writers;  // world
  std::vector<BodyKey> sense_readers;  // a body: its own key
  bool write_commands = false, read_commands = false;
  bool write_visits = false, read_visits = false;    // Pheromone, kind visit: robots -> depots
  bool write_replies = false, read_replies = false;  // Pheromone, kind reply: depots -> robots
  bool write_depot_status = false, read_depot_status = false;
  bool write_pose = false, read_pose = false;
  bool write_clock = false, read_clock = false;
  bool write_alive = false, read_alive = false;
  // Radio readers filter in DDS (a coarse box; the exact disc test is the link's) to this key's
  // address and a box set by set_filter (initially everything).
  BodyKey radio_self = kBroadcast;
  std::chrono::milliseconds liveliness_lease{2000};
  // How long a lost sample may wait for its repair. Fast DDS: each reliable writer heartbeats
  // every reader this often while samples are unacknowledged (in lock-step, always) and each
  // reader answers with an ACKNACK, lost or not; a NACK is ignored for half of it after a send.
  std::chrono::milliseconds repair_period{100};
  // Deliberately incompatible QoS, for the interop suite's negative case: best-effort writers
  // against reliable readers.
  bool best_effort_writers = false;
  // Real time: Sense and Command are best effort, latest only (a late Command is replaced by
  // the next one anyway), which halves the datagrams per tick.
  bool realtime = false;
  // DDS Security: the builtin plugins of both vendors read these files (none: no security).
  std::optional<SecurityFiles> security;
  // A process's second, third... participant (the rogue's attempts): Fast DDS takes the profile's
  // participant id plus this, as two of one process may not share one; Cyclone's participants
  // share their process's domain instance and ports anyway.
  int participant_offset = 0;
};

// A topic, reader or writer the vendor would not create: with DDS Security, one the
// participant's permissions do not grant (a participant refused is a plain runtime_error).
struct EntityRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The topics a participant of `spec` publishes and subscribes to: what its permissions grant.
Grants grants_of(const PortSpec& spec);

// An enum off the wire: any value at all may arrive; one outside the byte range becomes 255,
// which no enum of the protocol uses, and validation rejects it.
template <class E, class W>
E wire_enum(W v) {
  const auto x = static_cast<long long>(v);
  return static_cast<E>(x >= 0 && x < 255 ? static_cast<std::uint8_t>(x) : 255);
}

// Which DDS writer a sample came from (the vendor's publication handle, folded to 64 bits): the
// links bind each sender id to its writer, so that a participant forging another's id is caught.
using WriterId = std::uint64_t;

// Everything that arrived since the last drain, in arrival order; each *_from vector is aligned
// with its samples.
struct Arrivals {
  std::vector<Sense> senses;
  std::vector<Command> commands;
  std::vector<Pheromone> pheromones;
  std::vector<DepotStatus> depot_status;
  std::vector<Pose> poses;
  std::vector<Clock> clocks;
  std::vector<Pose> alive;  // liveliness tokens
  std::vector<WriterId> sense_from, command_from, pheromone_from, status_from, clock_from,
      alive_from;
  std::vector<WriterId> alive_writers_lost;  // liveliness-token writers whose lease lapsed
  void clear();
  bool empty() const;
};

struct PortStatus {
  int incompatible_qos = 0;  // offered or requested, any endpoint
  int matched_writers = 0;   // readers' view, summed
  int matched_readers = 0;   // writers' view, summed
};

class Port {
 public:
  virtual ~Port() = default;
  virtual void write(const Sense& s) = 0;
  virtual void write(const Command& c) = 0;
  virtual void write(const Pheromone& p) = 0;
  virtual void write(const DepotStatus& d) = 0;
  virtual void write(const Pose& p) = 0;
  virtual void write(const Clock& c) = 0;
  // A liveliness token on kAliveTopic (needs write_alive).
  virtual void write_alive(const Pose& token) = 0;
  // Moves every sample that arrived into `out` (appending).
  virtual void drain(Arrivals& out) = 0;
  // Blocks until a sample may be available or `timeout` passes.
  virtual void wait(std::chrono::microseconds timeout) = 0;
  // Called on the DDS receive thread whenever data (or a liveliness change) arrives, instead of
  // waking wait(): a process can then react without a thread switch per sample.
  virtual void set_data_callback(std::function<void()> callback) = 0;
  // Moves the radio readers' DDS filter box (Fast DDS: content filter parameters, evaluated on
  // the writer side when the writer knows the filter; Cyclone: a reader-side filter function).
  virtual void set_filter(const Vec2& centre, double half_extent) = 0;
  virtual PortStatus status() = 0;
  // Every endpoint this port created, its QoS read back from the vendor's entity.
  virtual std::vector<EndpointQos> endpoints() = 0;
};

std::unique_ptr<Port> make_fast_port(const PortSpec& spec);
std::unique_ptr<Port> make_cyclone_port(const PortSpec& spec);
std::unique_ptr<Port> make_port(const PortSpec& spec);

// The coarse DDS-level filter both backends apply to radio samples: discovery probes pass,
// samples addressed to someone else do not, and the sender must be inside the box.
struct RadioFilter {
  BodyKey self = kBroadcast;
  double cx = 0, cy = 0, half = 1e9;
  bool pass(std::uint32_t tick, BodyKey to, const Vec2& from) const {
    const bool for_me = to == kBroadcast || self == kBroadcast || to == self ||
                        (to == kAllDepots && is_depot(self)) ||
                        (to == kAllRobots && !is_depot(self));
    if (!for_me) return false;
    if (tick == kHelloTick) return true;
    return std::abs(from.x() - cx) <= half && std::abs(from.y() - cy) <= half;
  }
};

}  // namespace swarm::transport::dds
