// Vendor-neutral parts of the Port seam: names, the arrivals buffer, the factory.
#include "transport/dds/port.hpp"

namespace swarm::transport::dds {

const char* vendor_name(Vendor v) { return v == Vendor::kFast ? "fast" : "cyclone"; }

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

std::string sense_topic(BodyKey body) {
  // Topic names allow letters, digits and underscores only.
  return std::string(is_depot(body) ? "swarm_sense_depot_" : "swarm_sense_robot_") +
         std::to_string(body_index(body));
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
