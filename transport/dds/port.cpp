// Vendor-neutral parts of the Port seam: names, the arrivals buffer, the factory.
#include "transport/dds/port.hpp"

#include <cctype>

namespace swarm::transport::dds {

const char* vendor_name(Vendor v) {
  return v == Vendor::kFast ? "fast" : "cyclone";
}

bool parse_vendor(const std::string& name, Vendor& out) {
  if (name == "fast" || name == "fastdds") {
    out = Vendor::kFast;
    return true;
  }
  if (name == "cyclone" || name == "cyclonedds") {
    out = Vendor::kCyclone;
    return true;
  }
  return false;
}

std::string topic_name(const std::string& base, const std::string& part) {
  std::string name = base + "_" + part;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') ch = '_';
  return name;
}

std::string sense_topic(BodyKey body) {
  return topic_name("swarm_sense", body_name(body));  // swarm_sense_robot_3
}

Grants grants_of(const PortSpec& spec) {
  Grants g;
  for (BodyKey b : spec.sense_writers) g.publish.push_back(sense_topic(b));
  for (BodyKey b : spec.sense_readers) g.subscribe.push_back(sense_topic(b));
  const auto both = [&](bool write, bool read, const char* topic) {
    if (write) g.publish.emplace_back(topic);
    if (read) g.subscribe.emplace_back(topic);
  };
  both(spec.write_commands, spec.read_commands, kCommandTopic);
  both(spec.write_visits, spec.read_visits, kVisitTopic);
  both(spec.write_replies, spec.read_replies, kReplyTopic);
  both(spec.write_depot_status, spec.read_depot_status, kDepotStatusTopic);
  both(spec.write_pose, spec.read_pose, kPoseTopic);
  both(spec.write_clock, spec.read_clock, kClockTopic);
  both(spec.write_alive, spec.read_alive, kAliveTopic);
  return g;
}

void Arrivals::clear() {
  senses.clear();
  commands.clear();
  pheromones.clear();
  depot_status.clear();
  poses.clear();
  clocks.clear();
  alive.clear();
  sense_from.clear();
  command_from.clear();
  pheromone_from.clear();
  status_from.clear();
  clock_from.clear();
  alive_from.clear();
  alive_writers_lost.clear();
}

bool Arrivals::empty() const {
  return senses.empty() && commands.empty() && pheromones.empty() && depot_status.empty() &&
         poses.empty() && clocks.empty() && alive.empty() && alive_writers_lost.empty();
}

std::unique_ptr<Port> make_port(const PortSpec& spec) {
  return spec.vendor == Vendor::kFast ? make_fast_port(spec) : make_cyclone_port(spec);
}

}  // namespace swarm::transport::dds
