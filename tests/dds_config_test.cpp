// The DDS configuration the launcher generates: both vendors accept it, for small swarms and
// for the large ones whose Cyclone heartbeats are slowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "transport/dds/config.hpp"
#include "transport/dds/port.hpp"

namespace swarm::transport::dds {
namespace {

TEST(DdsConfig, CycloneHeartbeatsSlowOnlyInLargeSwarms) {
  NetworkConfig net;
  net.participants = kSlowHeartbeatParticipants;
  EXPECT_EQ(cyclone_config_xml(net).find("HeartbeatInterval"), std::string::npos);
  net.participants = kSlowHeartbeatParticipants + 1;
  EXPECT_NE(cyclone_config_xml(net).find("<HeartbeatInterval min=\"20 ms\" minsched=\"50 ms\" max=\"8 s\">1 s"),
            std::string::npos);
}

// A participant is created only if its vendor parses the whole file (Cyclone refuses unknown or
// malformed elements; Fast DDS a profile it cannot load), so this checks the XML, not a string.
TEST(DdsConfig, BothVendorsAcceptTheLargeSwarmConfiguration) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarm-dds-config-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  NetworkConfig net;
  net.participants = 200;
  net.participants_per_host = 208;
  export_config(write_config_files(dir.string(), net));
  for (const Vendor v : {Vendor::kCyclone, Vendor::kFast}) {
    PortSpec spec;
    spec.vendor = v;
    spec.domain = 57;
    spec.name = std::string("config-test-") + vendor_name(v);
    spec.write_clock = true;
    EXPECT_NO_THROW(make_port(spec)) << vendor_name(v);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarm::transport::dds
