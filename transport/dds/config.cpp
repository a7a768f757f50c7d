// Loopback-only DDS configuration: UDPv4 on one interface, no shared memory (it leaves
// /dev/shm files after a kill and never crosses vendors), room for hundreds of participants.
#include "transport/dds/config.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace swarm::transport::dds {

namespace {

// The server's GUID prefix: fixed, so that clients can name it ("SWRMDS" and the domain).
std::string fast_server_prefix(const NetworkConfig& net) {
  char b[64];
  std::snprintf(b, sizeof b, "53.57.52.4d.44.53.00.00.00.00.00.%02x", net.domain & 0xff);
  return b;
}

std::string fast_server_locator(const NetworkConfig& net) {
  return "<locator><udpv4><address>" + net.interface_address + "</address><port>" +
         std::to_string(discovery_port(net, net.domain, net.fast_server_index)) +
         "</port></udpv4></locator>";
}

// The discovery_config lines of a Discovery Server swarm: the server's role, or a client's list
// of its one server.
std::string fast_server_xml(const NetworkConfig& net) {
  if (net.fast_server_index < 0) return "";
  if (net.fast_server_index == net.participant_index)
    return "            <discoveryProtocol>SERVER</discoveryProtocol>\n";
  return "            <discoveryProtocol>CLIENT</discoveryProtocol>\n"
         "            <discoveryServersList><RemoteServer prefix=\"" +
         fast_server_prefix(net) + "\"><metatrafficUnicastLocatorList>" + fast_server_locator(net) +
         "</metatrafficUnicastLocatorList></RemoteServer></discoveryServersList>\n";
}

}  // namespace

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
    << net.interface_address << R"(</address></interfaceWhiteList>
        <receiveBufferSize>)"
    << net.socket_buffer_bytes << R"(</receiveBufferSize>
        <sendBufferSize>)"
    << net.socket_buffer_bytes << "</sendBufferSize>\n";
  if (!net.multicast && net.participant_index < 0)  // participant ids probed on each initial peer
    x << "        <maxInitialPeersRange>" << net.participants_per_host
      << "</maxInitialPeersRange>\n";
  x << R"(      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="swarm_participant" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>swarm_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
)";
  if (net.participant_index >= 0)
    x << "        <participantID>" << net.participant_index << "</participantID>\n";
  // Each announcement goes to every peer (N^2 datagrams per interval): in swarms of more than 64,
  // as for Cyclone, 20 s between them and a 120 s lease instead of Fast DDS's 3 s and 20 s.
  const bool large = net.participants > kSlowHeartbeatParticipants;
  x << "        <builtin>\n          <discovery_config>\n"
    << "            <leaseDuration><sec>" << (large ? 120 : 20) << "</sec></leaseDuration>\n"
    << "            <leaseAnnouncement><sec>"
    << (net.announce_s > 0 ? net.announce_s
        : large            ? 20
                           : 3)
    << "</sec></leaseAnnouncement>\n"
    << fast_server_xml(net) << "          </discovery_config>\n";
  if (net.fast_server_index >= 0) {
    // Discovery goes through the server alone: no initial peers.
  } else if (!net.multicast) {
    x << "          <avoid_builtin_multicast>true</avoid_builtin_multicast>\n";
    x << "          <initialPeersList>\n";
    if (net.participant_index >= 0)
      // With an empty list a Fast DDS 2.9 hub was seen to match nothing and to leave shared
      // memory files (its default transports: the profile was not applied): a hub with no
      // other hub names everyone.
      for (int i : net.fast_peer_indices && !net.fast_peer_indices->empty() ? *net.fast_peer_indices
                                                                            : net.peer_indices)
        x << "            <locator><udpv4><address>" << net.interface_address << "</address><port>"
          << discovery_port(net, net.domain, i) << "</port></udpv4></locator>\n";
    else
      for (const auto& p : net.unicast_peers)
        x << "            <locator><udpv4><address>" << p << "</address></udpv4></locator>\n";
    x << "          </initialPeersList>\n";
  }
  const bool server = net.fast_server_index >= 0 && net.fast_server_index == net.participant_index;
  if (server)  // where its clients look for it
    x << "          <metatrafficUnicastLocatorList>" << fast_server_locator(net)
      << "</metatrafficUnicastLocatorList>\n";
  x << "        </builtin>\n";
  if (server) x << "        <prefix>" << fast_server_prefix(net) << "</prefix>\n";
  x << R"(        <port>
          <portBase>7400</portBase>
          <domainIDGain>)"
    << net.domain_gain << R"(</domainIDGain>
          <participantIDGain>2</participantIDGain>
          <offsetd0>0</offsetd0><offsetd1>10</offsetd1><offsetd2>1</offsetd2><offsetd3>11</offsetd3>
        </port>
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
    << (!net.multicast       ? "false"
        : net.multicast_data ? "true"
                             : "spdp")
    << R"(</AllowMulticast>
    </General>
    <Discovery>
      <!-- Hundreds of participants starting at once starve for CPU: a 10 s lease (the default)
           expires before renewals get through, and their endpoints are dropped. Each SPDP
           announcement goes to every peer by unicast as well as to the group (N^2 datagrams per
           interval): 60 s between them in swarms of more than 64. -->
      <LeaseDuration>120 s</LeaseDuration>
      <SPDPInterval>)"
    << (net.announce_s > 0                              ? net.announce_s
        : net.participants > kSlowHeartbeatParticipants ? 60
                                                        : 20)
    << R"( s</SPDPInterval>
      <ParticipantIndex>)"
    << (net.participant_index >= 0 ? "0" : "auto") << R"(</ParticipantIndex>
      <MaxAutoParticipantIndex>)"
    << std::min(max_participants(net) - 1, std::max(net.participants_per_host, 64))
    << R"(</MaxAutoParticipantIndex>
)";
  // Cyclone takes a fixed index only below 120: index 0 on a base moved by the index gives the
  // same ports (with multicast off, the base moves nothing else).
  x << "      <Ports>\n        <Base>"
    << 7400 + (net.participant_index >= 0 ? 2 * net.participant_index : 0) << R"(</Base>
        <DomainGain>)"
    << net.domain_gain << R"(</DomainGain>
        <ParticipantGain>2</ParticipantGain>
        <MulticastMetaOffset>0</MulticastMetaOffset>
        <UnicastMetaOffset>10</UnicastMetaOffset>
        <MulticastDataOffset>1</MulticastDataOffset>
        <UnicastDataOffset>11</UnicastDataOffset>
      </Ports>
)";
  if (!net.multicast) {
    x << "      <Peers>\n";
    if (net.participant_index >= 0)
      for (int i : net.peer_indices)
        x << "        <Peer address=\"" << net.interface_address << ":"
          << discovery_port(net, net.domain, i) << "\"/>\n";
    else
      for (const auto& p : net.unicast_peers) x << "        <Peer address=\"" << p << "\"/>\n";
    x << "      </Peers>\n";
  }
  x << R"(    </Discovery>
    <Internal>
)";
  // While any matched reader has not answered a heartbeat (a participant that joined), each
  // reliable writer heartbeats all its readers, and each answers: for the five built-in writers
  // of 17 hubs, all through a start. At 100 ms (the default) discovery of a hundred never ended;
  // at 1 s they were 2/3 of a 200-robot start's datagrams; at 4 s discovery of 400 took 178 s
  // instead of 485 (8 s: 180 s). A new reader is still heartbeated at once (docs/distributed.md).
  if (net.participants > kSlowHeartbeatParticipants) {
    x << "      <HeartbeatInterval min=\"20 ms\" minsched=\"50 ms\" max=\"8 s\">4 "
         "s</HeartbeatInterval>\n";
  } else if (net.repair_ms > 0) {
    x << "      <HeartbeatInterval min=\"" << std::min(net.repair_ms, 5) << " ms\" minsched=\""
      << net.repair_ms << " ms\" max=\"8 s\">" << net.repair_ms << " ms</HeartbeatInterval>\n"
      << "      <NackDelay>0 ms</NackDelay>\n";
  }
  if (net.secure) x << "      <PreEmptiveAckDelay>500 ms</PreEmptiveAckDelay>\n";
  x << R"(      <SocketReceiveBufferSize min="default" max=")" << net.socket_buffer_bytes << R"(B"/>
      <SocketSendBufferSize min="default" max=")"
    << net.socket_buffer_bytes << R"(B"/>
    </Internal>
  </Domain>
</CycloneDDS>
)";
  return x.str();
}

int max_participants(const NetworkConfig& net) {
  return (net.domain_gain - 12) / 2;
}

int max_domain(const NetworkConfig& net) {
  return (65535 - 7400) / net.domain_gain - 1;
}

int taken_port(const NetworkConfig& net, int domain, int participants) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  if (inet_pton(AF_INET, net.interface_address.c_str(), &a.sin_addr) != 1) return 0;
  for (int i = 0; i < participants; ++i) {
    for (int port : {discovery_port(net, domain, i), discovery_port(net, domain, i) + 1}) {
      const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
      if (fd < 0) return 0;
      a.sin_port = htons(static_cast<std::uint16_t>(port));
      const bool held =
          bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 && errno == EADDRINUSE;
      close(fd);
      if (held) return port;
    }
  }
  return 0;
}

int discovery_port(const NetworkConfig& net, int domain, int participant_index) {
  return 7400 + net.domain_gain * domain + 10 + 2 * participant_index;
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

std::vector<std::string> config_env(const ConfigFiles& files) {
  return {"FASTRTPS_DEFAULT_PROFILES_FILE=" + files.fast_profile,
          "CYCLONEDDS_URI=file://" + files.cyclone_config};
}

void export_config(const ConfigFiles& files) {
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", files.fast_profile.c_str(), 1);
  setenv("CYCLONEDDS_URI", ("file://" + files.cyclone_config).c_str(), 1);
}

}  // namespace swarm::transport::dds
