// The QoS table (transport/dds/qos.hpp) is what each vendor's endpoints get: a port of each
// vendor with every endpoint, in each mode, read back from the entities the vendor created.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "transport/dds/config.hpp"
#include "transport/dds/port.hpp"

using namespace swarm;
using namespace swarm::transport::dds;

namespace {

// A participant with one endpoint of every kind each way, on loopback only.
std::unique_ptr<Port> port_with_everything(Vendor v, bool realtime) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("swarm-qos-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  export_config(write_config_files(dir.string(), NetworkConfig{}));
  PortSpec spec;
  spec.vendor = v;
  spec.domain = 23;  // below the ephemeral range, as every test's (docs/distributed.md)
  spec.name = "qos-test";
  spec.realtime = realtime;
  spec.sense_writers = {robot_key(0)};
  spec.sense_readers = {robot_key(0)};
  spec.write_commands = spec.read_commands = spec.write_visits = spec.read_visits = true;
  spec.write_replies = spec.read_replies = spec.write_depot_status = true;
  spec.read_depot_status = spec.write_pose = spec.read_pose = spec.write_clock = true;
  spec.read_clock = spec.write_alive = spec.read_alive = true;
  auto port = make_port(spec);
  std::filesystem::remove_all(dir);
  return port;
}

// The topic an endpoint of `kind` must be on.
std::string topic_of(TopicKind kind) {
  switch (kind) {
    case TopicKind::kSense:
      return sense_topic(robot_key(0));
    case TopicKind::kCommand:
      return kCommandTopic;
    case TopicKind::kVisit:
      return kVisitTopic;
    case TopicKind::kReply:
      return kReplyTopic;
    case TopicKind::kDepotStatus:
      return kDepotStatusTopic;
    case TopicKind::kPose:
      return kPoseTopic;
    case TopicKind::kClock:
      return kClockTopic;
    case TopicKind::kAlive:
      return kAliveTopic;
  }
  return "?";
}

void expect_the_table(Vendor v, bool realtime) {
  const auto endpoints = port_with_everything(v, realtime)->endpoints();
  std::set<std::pair<TopicKind, bool>> seen;
  for (const auto& e : endpoints) {
    const std::string what = std::string(vendor_name(v)) +
                             (realtime ? " realtime " : " lockstep ") + topic_kind_name(e.kind) +
                             (e.writer ? " writer" : " reader");
    seen.insert({e.kind, e.writer});
    EXPECT_EQ(e.topic, topic_of(e.kind)) << what;
    TopicQos want = topic_qos(e.kind, realtime);
    if (e.writer) want.reader_keeps_all = false;  // writers keep the last `depth`
    TopicQos got = e.qos;
    if (got.reader_keeps_all) got.depth = want.depth;  // KEEP_ALL has no depth to compare
    EXPECT_EQ(got.reliable, want.reliable) << what;
    EXPECT_EQ(got.transient_local, want.transient_local) << what;
    EXPECT_EQ(got.depth, want.depth) << what;
    EXPECT_EQ(got.reader_keeps_all, want.reader_keeps_all) << what;
    EXPECT_EQ(got.manual_liveliness, want.manual_liveliness) << what;
  }
  EXPECT_EQ(seen.size(), 2 * std::size(kTopicKinds)) << "an endpoint of every kind, each way";
}

}  // namespace

TEST(QosTable, RowsSayWhatTheModesNeed) {
  // Lock-step: every sample of Sense and Command, kept for late joiners where discovery needs it.
  EXPECT_TRUE(topic_qos(TopicKind::kSense, false).reliable);
  EXPECT_TRUE(topic_qos(TopicKind::kSense, false).reader_keeps_all);
  EXPECT_FALSE(topic_qos(TopicKind::kSense, true).reliable);  // real time: latest only
  EXPECT_EQ(topic_qos(TopicKind::kCommand, true).depth, 1);
  EXPECT_TRUE(topic_qos(TopicKind::kVisit, true).reliable);  // radio stays reliable
  EXPECT_TRUE(topic_qos(TopicKind::kAlive, true).manual_liveliness);
  EXPECT_FALSE(topic_qos(TopicKind::kPose, false).reliable);           // telemetry
  EXPECT_FALSE(topic_qos(TopicKind::kClock, false).reader_keeps_all);  // depth 1
}

TEST(QosTable, CycloneEndpointsGetTheTableLockstep) {
  expect_the_table(Vendor::kCyclone, false);
}
TEST(QosTable, CycloneEndpointsGetTheTableRealtime) {
  expect_the_table(Vendor::kCyclone, true);
}
TEST(QosTable, FastDdsEndpointsGetTheTableLockstep) {
  expect_the_table(Vendor::kFast, false);
}
TEST(QosTable, FastDdsEndpointsGetTheTableRealtime) {
  expect_the_table(Vendor::kFast, true);
}
