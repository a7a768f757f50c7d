// The DDS configuration the launcher generates for large swarms, whose Cyclone heartbeats are
// slowed: Cyclone accepts it.
#include <gtest/gtest.h>

#include <filesystem>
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
  EXPECT_NE(cyclone_config_xml(net).find("HeartbeatInterval"), std::string::npos);
  EXPECT_NE(cyclone_config_xml(net).find("<SPDPInterval>60 s</SPDPInterval>"), std::string::npos);
}

// Cyclone creates a participant only if it parses the whole file (it refuses unknown or malformed
// elements), so this checks the XML, not a string. The Fast DDS profile does not depend on the
// swarm's size.
TEST(DdsConfig, CycloneAcceptsTheLargeSwarmConfiguration) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarm-dds-config-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  NetworkConfig net;
  net.participants = 200;
  net.participants_per_host = 208;
  export_config(write_config_files(dir.string(), net));
  PortSpec spec;
  spec.vendor = Vendor::kCyclone;
  spec.domain = 57;
  spec.name = "config-test";
  spec.write_clock = true;
  EXPECT_NO_THROW(make_port(spec));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarm::transport::dds
