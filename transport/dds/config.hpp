// DDS configuration files the launcher writes for its processes: a Fast DDS XML profile and a
// Cyclone DDS XML config, loopback-only by default, and the environment that points at them.
#pragma once

#include <string>
#include <vector>

namespace swarm::transport::dds {

struct NetworkConfig {
  std::string interface_address = "127.0.0.1";  // the only interface DDS may use
  bool multicast = true;                        // discovery by multicast on that interface
  std::vector<std::string> unicast_peers;       // with multicast off: where to look for peers
  int participants_per_host = 64;               // unicast: port range probed per peer
};

// Writes `dir`/fastdds.xml and `dir`/cyclonedds.xml; returns their paths.
struct ConfigFiles {
  std::string fast_profile;
  std::string cyclone_config;
};
ConfigFiles write_config_files(const std::string& dir, const NetworkConfig& net);

std::string fast_profile_xml(const NetworkConfig& net);
std::string cyclone_config_xml(const NetworkConfig& net);

// FASTRTPS_DEFAULT_PROFILES_FILE and CYCLONEDDS_URI, for this process and its children.
void export_config(const ConfigFiles& files);

}  // namespace swarm::transport::dds
