// The DDS configuration the launcher generates for large swarms, whose Cyclone heartbeats are
// slowed: Cyclone accepts it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "transport/dds/config.hpp"
#include "transport/dds/port.hpp"

namespace swarm::transport::dds {
namespace {

TEST(DdsConfig, CycloneHeartbeatsAndAnnouncementsSlowOnlyInLargeSwarms) {
  NetworkConfig net;
  net.participants = kSlowHeartbeatParticipants;
  EXPECT_EQ(cyclone_config_xml(net).find("HeartbeatInterval"), std::string::npos);
  EXPECT_NE(cyclone_config_xml(net).find("<SPDPInterval>20 s</SPDPInterval>"), std::string::npos);
  net.participants = kSlowHeartbeatParticipants + 1;
  // 4 s, the period docs/distributed.md measured discovery of 200 and 400 robots with.
  EXPECT_NE(cyclone_config_xml(net).find(">4 s</HeartbeatInterval>"), std::string::npos);
  EXPECT_NE(cyclone_config_xml(net).find("<SPDPInterval>60 s</SPDPInterval>"), std::string::npos);
}

// Fast DDS announces each participant to every peer: every 3 s (its default) in small swarms,
// every 20 s with a 120 s lease beyond kSlowHeartbeatParticipants. The two profiles differ only
// in these numbers.
TEST(DdsConfig, FastAnnouncementsSlowOnlyInLargeSwarms) {
  NetworkConfig net;
  net.participants = kSlowHeartbeatParticipants;
  EXPECT_NE(fast_profile_xml(net).find("<leaseAnnouncement><sec>3</sec></leaseAnnouncement>"),
            std::string::npos);
  EXPECT_NE(fast_profile_xml(net).find("<leaseDuration><sec>20</sec></leaseDuration>"),
            std::string::npos);
  net.participants = kSlowHeartbeatParticipants + 1;
  EXPECT_NE(fast_profile_xml(net).find("<leaseAnnouncement><sec>20</sec></leaseAnnouncement>"),
            std::string::npos);
  EXPECT_NE(fast_profile_xml(net).find("<leaseDuration><sec>120</sec></leaseDuration>"),
            std::string::npos);
}

// Cyclone creates a participant only if it parses the whole file (it refuses unknown or malformed
// elements), so this checks the XML, not a string.
// Creates a Cyclone participant on `domain` from the files written for `net`.
void expect_cyclone_accepts(const NetworkConfig& net, int domain) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("swarm-dds-config-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  export_config(write_config_files(dir.string(), net));
  PortSpec spec;
  spec.vendor = Vendor::kCyclone;
  spec.domain = domain;
  spec.name = "config-test";
  spec.write_clock = true;
  EXPECT_NO_THROW(make_port(spec));
  std::filesystem::remove_all(dir);
}

TEST(DdsConfig, CycloneAcceptsTheLargeSwarmConfiguration) {
  NetworkConfig net;
  net.participants = 200;
  net.participants_per_host = 208;
  expect_cyclone_accepts(net, 57);
}

// Role-scoped discovery: a fixed participant index, announcements only to the named peers'
// discovery ports. Cyclone takes fixed indices only below 120: a robot at index 140 gets index 0
// on a moved port base, which must give the ports of index 140, and Cyclone must accept it.
TEST(DdsConfig, FixedIndexAnnouncesOnlyToNamedPeers) {
  NetworkConfig net;
  net.multicast = false;
  net.participant_index = 140;
  net.domain = 3;
  net.peer_indices = {0, 1, 16};
  EXPECT_EQ(discovery_port(net, 3, 140), 7400 + 3000 + 10 + 280);
  const std::string cyc = cyclone_config_xml(net);
  EXPECT_NE(cyc.find("<ParticipantIndex>0</ParticipantIndex>"), std::string::npos);
  EXPECT_NE(cyc.find("<Base>" + std::to_string(7400 + 280) + "</Base>"), std::string::npos);
  EXPECT_NE(cyc.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  for (int i : {0, 1, 16})
    EXPECT_NE(
        cyc.find("<Peer address=\"127.0.0.1:" + std::to_string(discovery_port(net, 3, i)) + "\"/>"),
        std::string::npos);
  EXPECT_EQ(cyc.find(":" + std::to_string(discovery_port(net, 3, 2)) + "\""), std::string::npos);
  const std::string fast = fast_profile_xml(net);
  EXPECT_NE(fast.find("<participantID>140</participantID>"), std::string::npos);
  EXPECT_NE(fast.find("<avoid_builtin_multicast>true</avoid_builtin_multicast>"),
            std::string::npos);
  EXPECT_EQ(fast.find("maxInitialPeersRange"), std::string::npos);
  for (int i : {0, 1, 16})
    EXPECT_NE(fast.find("<port>" + std::to_string(discovery_port(net, 3, i)) + "</port>"),
              std::string::npos);

  net.domain = 24;  // no test launches there; its ports stay below the ephemeral range
  expect_cyclone_accepts(net, 24);
}

// A hub (world or depot) in a Fast DDS swarm names only the other hubs in its Fast DDS profile,
// and still everyone in its Cyclone config: Fast DDS hubs that announce to robots get flooded.
TEST(DdsConfig, FastDdsHubNamesOnlyHubs) {
  NetworkConfig net;
  net.multicast = false;
  net.participant_index = 1;
  net.domain = 3;
  net.peer_indices = {0, 2, 3, 40, 41};
  net.fast_peer_indices = std::vector<int>{0, 2};
  const std::string fast = fast_profile_xml(net);
  const std::string cyc = cyclone_config_xml(net);
  auto named = [&](const std::string& xml, int i, const char* before, const char* after) {
    std::string needle = before;
    needle += std::to_string(discovery_port(net, 3, i));
    needle += after;
    return xml.find(needle) != std::string::npos;
  };
  for (int i : {0, 2}) {
    EXPECT_TRUE(named(fast, i, "<port>", "</port>")) << i;
    EXPECT_TRUE(named(cyc, i, ":", "\"")) << i;
  }
  for (int i : {3, 40, 41}) {
    EXPECT_FALSE(named(fast, i, "<port>", "</port>")) << i;
    EXPECT_TRUE(named(cyc, i, ":", "\"")) << i;
  }
  // A hub with no other hub: never an empty initialPeersList (config.cpp says why).
  net.fast_peer_indices = std::vector<int>{};
  const std::string alone = fast_profile_xml(net);
  for (int i : {0, 2, 3, 40, 41}) EXPECT_TRUE(named(alone, i, "<port>", "</port>")) << i;
}

// A Fast DDS profile that does not parse is refused with its name, not run on Fast DDS's defaults
// (other ports and transports, whose participant then waits out discovery).
TEST(DdsConfig, AFastDdsProfileThatDoesNotParseIsRefused) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("swarm-bad-profile-" + std::to_string(::getpid()) + ".xml");
  {
    std::ofstream out(file);
    out << "<dds><profiles><participant profile_name=\"p\"><rtps><nonsense/></rtps>"
           "</participant></profiles></dds>\n";
  }
  ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", file.c_str(), 1);
  PortSpec spec;
  spec.vendor = Vendor::kFast;
  spec.domain = 24;
  spec.name = "bad-profile-test";
  spec.write_clock = true;
  try {
    make_port(spec);
    ADD_FAILURE() << "a participant was created from a profile that does not parse";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace swarm::transport::dds
