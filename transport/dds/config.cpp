// Loopback-only DDS configuration: UDPv4 on one interface, no shared memory (it leaves
// /dev/shm files after a kill and never crosses vendors), room for hundreds of participants.
#include "transport/dds/config.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace swarm::transport::dds {

std::string fast_profile_xml(const NetworkConfig& net) {
  std::ostringstream x;
  x << R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>swarm_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>)"
    << net.interface_address << "</address></interfaceWhiteList>\n";
  if (!net.multicast)  // participant ids probed on each initial peer
    x << "        <maxInitialPeersRange>" << net.participants_per_host << "</maxInitialPeersRange>\n";
  x << R"(      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="swarm_participant" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>swarm_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>20</sec></leaseDuration>
            <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
          </discovery_config>
)";
  if (!net.multicast) {
    x << "          <avoid_builtin_multicast>true</avoid_builtin_multicast>\n";
    x << "          <initialPeersList>\n";
    for (const auto& p : net.unicast_peers)
      x << "            <locator><udpv4><address>" << p << "</address></udpv4></locator>\n";
    x << "          </initialPeersList>\n";
  }
  x << R"(        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
)";
  return x.str();
}

std::string cyclone_config_xml(const NetworkConfig& net) {
  std::ostringstream x;
  x << R"(<?xml version="1.0" encoding="UTF-8" ?>
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address=")"
    << net.interface_address << "\" multicast=\"" << (net.multicast ? "true" : "false") << R"("/>
      </Interfaces>
      <AllowMulticast>)"
    // Multicast for participant discovery only: Debian's Fast DDS 2.9 aborts (a statistics
    // assertion) when it sends user data to a Cyclone multicast locator.
    << (net.multicast ? "spdp" : "false") << R"(</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>)"
    << std::max(net.participants_per_host, 120) << R"(</MaxAutoParticipantIndex>
)";
  if (!net.multicast) {
    x << "      <Peers>\n";
    for (const auto& p : net.unicast_peers) x << "        <Peer address=\"" << p << "\"/>\n";
    x << "      </Peers>\n";
  }
  x << R"(    </Discovery>
  </Domain>
</CycloneDDS>
)";
  return x.str();
}

ConfigFiles write_config_files(const std::string& dir, const NetworkConfig& net) {
  ConfigFiles f{dir + "/fastdds.xml", dir + "/cyclonedds.xml"};
  auto write = [](const std::string& path, const std::string& text) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    out << text;
  };
  write(f.fast_profile, fast_profile_xml(net));
  write(f.cyclone_config, cyclone_config_xml(net));
  return f;
}

void export_config(const ConfigFiles& files) {
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", files.fast_profile.c_str(), 1);
  setenv("CYCLONEDDS_URI", ("file://" + files.cyclone_config).c_str(), 1);
}

}  // namespace swarm::transport::dds
