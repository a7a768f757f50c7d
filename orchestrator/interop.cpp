// The interoperability matrix: known samples of every type, field-by-field checks, a QoS
// mismatch that must be reported, and the radio range and address filters across vendors.
#include "orchestrator/interop.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "orchestrator/supervisor.hpp"
#include "transport/dds/config.hpp"
#include "transport/dds/links.hpp"
#include "transport/dds/port.hpp"
#include "transport/dds/security.hpp"

namespace swarm::orchestrator {
namespace {

namespace dds = swarm::transport::dds;
using SteadyClock = std::chrono::steady_clock;

constexpr BodyKey kMe = robot_key(7);
constexpr double kRadius = 2.0, kSlack = 1.0;

// --- known samples: every field set, sequences with several elements, awkward values ---------

Sense sample_sense() {
  Sense s;
  s.body = kMe;
  s.tick = 123456;
  s.position = {1.25, -3.5};
  s.heading = -2.75;
  s.radio_position = {1.5, -3.25};
  s.carrying = true;
  s.carried_density = 7;
  s.load = 42;
  s.resources.push_back({11, Vec2(0.1, 0.2)});
  s.resources.push_back({4000000000u, Vec2(-4.9, 4.9)});
  s.neighbors.push_back({Vec2(0.1, -0.2)});
  for (std::size_t i = 0; i < s.proximity.capacity(); ++i)
    s.proximity.push_back(i % 5 ? 0.0 : 0.1 + 0.037 * i);
  s.beacons.push_back({2, Vec2(2.5, 2.5), 0.25});
  s.beacons.push_back({0, Vec2(-2.5, -2.5), 0.15, false});
  s.has_oracle_goal = true;
  s.oracle_goal = Vec2(1.25, -3.5);
  s.manifest.push_back({depot_key(3), {2, 1}});
  return s;
}

Command sample_command() {
  Command c;
  c.body = kMe;
  c.tick = 99;
  c.linear_speed = 0.16;
  c.angular_speed = -1.33;
  c.pickup = true;
  c.resource = 17;
  c.drop = true;
  c.activity = Activity::kAvoiding;
  c.goal_seq = 5;
  c.goal_remembered = true;
  c.goal = {3.75, -0.5};
  c.sends.push_back({depot_key(1), {1, 0}});
  c.sends.push_back({kBroadcast, {0, 3}});
  return c;
}

Pheromone sample_pheromone() {
  Pheromone p;
  p.tick = 77;
  p.sender = depot_key(2);
  p.to = kMe;
  p.seq = 9;
  p.sender_position = {0.5, 0.25};
  p.kind = PheromoneKind::kReply;
  p.request = true;
  p.has_sighting = true;
  p.sighting = {Vec2(1, 2), 0.5, 3};
  p.waypoints = {{Vec2(3, -3), 0.999, 4}, {Vec2(-1.5, 2.25), 0.001, 0}, {Vec2(4.9, 4.9), 1.0, 8}};
  p.news = {{1, 7, false}, {3, 9, true}};
  return p;
}

DepotStatus sample_status() {
  return {
      32, depot_key(2), 4, {0.5, 0.25}, {-2.5, 2.5}, 0.15, 12, 5, {{0, 30, false}, {1, 31, true}}};
}
Pose sample_pose() {
  return {64, kMe, {1.0, -1.0}, 3.0, Activity::kSearching, true};
}
Clock sample_clock() {
  return {1000, 31.25, RunPhase::kRunning};
}

// --- field-by-field comparison: the first difference, or empty -------------------------------

std::string diff(const char* what, bool same) {
  return same ? "" : std::string(what) + " differs";
}

std::string compare(const Sense& a, const Sense& b) {
  if (a.body != b.body || a.tick != b.tick) return "body/tick differ";
  if (a.position != b.position || a.heading != b.heading || a.radio_position != b.radio_position)
    return "pose differs";
  if (a.carrying != b.carrying || a.carried_density != b.carried_density || a.load != b.load)
    return "carrying/density/load differ";
  if (a.resources.size() != b.resources.size()) return "resources length differs";
  for (std::size_t i = 0; i < a.resources.size(); ++i)
    if (a.resources[i].id != b.resources[i].id ||
        a.resources[i].position != b.resources[i].position)
      return "resources[" + std::to_string(i) + "] differs";
  if (a.neighbors.size() != b.neighbors.size() ||
      (a.neighbors.size() && a.neighbors[0].offset != b.neighbors[0].offset))
    return "neighbors differ";
  if (a.proximity.size() != b.proximity.size() ||
      !std::equal(a.proximity.begin(), a.proximity.end(), b.proximity.begin()))
    return "proximity differs";
  if (a.has_oracle_goal != b.has_oracle_goal || a.oracle_goal != b.oracle_goal)
    return "oracle_goal differs";
  if (a.beacons.size() != b.beacons.size()) return "beacons length differs";
  for (std::size_t i = 0; i < a.beacons.size(); ++i)
    if (a.beacons[i].depot != b.beacons[i].depot ||
        a.beacons[i].position != b.beacons[i].position ||
        a.beacons[i].radius != b.beacons[i].radius || a.beacons[i].open != b.beacons[i].open)
      return "beacons[" + std::to_string(i) + "] differs";
  if (a.manifest.size() != b.manifest.size()) return "manifest length differs";
  for (std::size_t i = 0; i < a.manifest.size(); ++i)
    if (a.manifest[i].sender != b.manifest[i].sender ||
        a.manifest[i].counts[0] != b.manifest[i].counts[0] ||
        a.manifest[i].counts[1] != b.manifest[i].counts[1])
      return "manifest[" + std::to_string(i) + "] differs";
  return "";
}

std::string compare(const Command& a, const Command& b) {
  if (a.body != b.body || a.tick != b.tick) return "body/tick differ";
  if (a.linear_speed != b.linear_speed || a.angular_speed != b.angular_speed)
    return "speeds differ";
  if (a.pickup != b.pickup || a.resource != b.resource || a.drop != b.drop)
    return "pickup/drop differ";
  if (a.activity != b.activity) return "activity differs";
  if (a.goal_seq != b.goal_seq || a.goal_remembered != b.goal_remembered || a.goal != b.goal)
    return "goal differs";
  if (a.sends.size() != b.sends.size()) return "sends length differs";
  for (std::size_t i = 0; i < a.sends.size(); ++i)
    if (a.sends[i].to != b.sends[i].to || a.sends[i].counts[0] != b.sends[i].counts[0] ||
        a.sends[i].counts[1] != b.sends[i].counts[1])
      return "sends[" + std::to_string(i) + "] differs";
  return "";
}

bool same(const std::vector<DepotNews>& a, const std::vector<DepotNews>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].depot != b[i].depot || a[i].tick != b[i].tick || a[i].alive != b[i].alive)
      return false;
  return true;
}

bool same(const Waypoint& a, const Waypoint& b) {
  return a.position == b.position && a.strength == b.strength && a.density == b.density;
}

std::string compare(const Pheromone& a, const Pheromone& b) {
  if (a.tick != b.tick || a.sender != b.sender || a.to != b.to || a.seq != b.seq)
    return "header differs";
  if (a.sender_position != b.sender_position) return "sender_position differs";
  if (a.kind != b.kind || a.request != b.request || a.has_sighting != b.has_sighting)
    return "flags differ";
  if (!same(a.sighting, b.sighting)) return "sighting differs";
  if (a.waypoints.size() != b.waypoints.size()) return "waypoints length differs";
  for (std::size_t i = 0; i < a.waypoints.size(); ++i)
    if (!same(a.waypoints[i], b.waypoints[i]))
      return "waypoints[" + std::to_string(i) + "] differs";
  if (!same(a.news, b.news)) return "news differs";
  return "";
}

std::string compare(const DepotStatus& a, const DepotStatus& b) {
  return diff("DepotStatus", a.tick == b.tick && a.depot == b.depot && a.seq == b.seq &&
                                 a.sender_position == b.sender_position &&
                                 a.position == b.position && a.radius == b.radius &&
                                 a.load == b.load && a.waypoints == b.waypoints &&
                                 same(a.news, b.news));
}
std::string compare(const Pose& a, const Pose& b) {
  return diff("Pose", a.tick == b.tick && a.body == b.body && a.position == b.position &&
                          a.heading == b.heading && a.activity == b.activity &&
                          a.carrying == b.carrying);
}
std::string compare(const Clock& a, const Clock& b) {
  return diff("Clock", a.tick == b.tick && a.sim_time_s == b.sim_time_s && a.phase == b.phase);
}

// --- endpoints per case ------------------------------------------------------------------------

dds::PortSpec spec_for(const std::string& type, bool writer, const std::string& vendor,
                       int domain) {
  dds::PortSpec s;
  dds::parse_vendor(vendor, s.vendor);
  s.domain = domain;
  s.name = writer ? "interop_pub" : "interop_sub";
  s.radio_self = kMe;
  if (type == "Sense") (writer ? s.sense_writers : s.sense_readers) = {kMe};
  if (type == "Command") (writer ? s.write_commands : s.read_commands) = true;
  if (type == "Pheromone" || type == "RangeFilter")
    (writer ? s.write_replies : s.read_replies) = true;
  if (type == "DepotStatus" || type == "RangeFilter")
    (writer ? s.write_depot_status : s.read_depot_status) = true;
  if (type == "Pose") (writer ? s.write_pose : s.read_pose) = true;
  if (type == "Clock") (writer ? s.write_clock : s.read_clock) = true;
  return s;
}

// Range case samples: (DepotStatus seq, position) and pheromones (seq, to, position).
const std::pair<std::uint32_t, Vec2> kStatusAt[] = {{1, {1.0, 0.5}}, {2, {2.5, 2.5}}, {3, {8, 8}}};
struct AddressedAt {
  std::uint32_t seq;
  BodyKey to;
  Vec2 at;
};
const AddressedAt kPheromoneAt[] = {
    {11, kMe, {0.5, -0.5}}, {12, robot_key(8), {0.5, -0.5}}, {13, kMe, {-9, 0}}};

void publish_once(dds::Port& port, const std::string& type) {
  if (type == "Sense") port.write(sample_sense());
  if (type == "Command") port.write(sample_command());
  if (type == "Pheromone") port.write(sample_pheromone());
  if (type == "DepotStatus") port.write(sample_status());
  if (type == "Pose") port.write(sample_pose());
  if (type == "Clock") port.write(sample_clock());
  if (type == "RangeFilter") {
    for (const auto& [seq, at] : kStatusAt) {
      DepotStatus d = sample_status();
      d.seq = seq;
      d.sender_position = at;
      port.write(d);
    }
    for (const auto& p : kPheromoneAt) {
      Pheromone x = sample_pheromone();
      x.seq = p.seq;
      x.to = p.to;
      x.sender_position = p.at;
      port.write(x);
    }
  }
}

std::atomic<bool> g_peer_stop{false};

ProcessSpec peer_spec(const InteropCase& c, int domain, double seconds,
                      const std::string& security_dir) {
  InteropPeerArgs a{c.pub, c.type, domain, seconds, c.incompatible, security_dir};
  ProcessSpec spec;
  spec.name = "interop-peer";
  spec.argv = {this_executable()};
  for (auto& x : a.to_argv()) spec.argv.push_back(x);
  return spec;  // its output: the terminal's
}

template <class T>
std::string check_received(const std::vector<T>& got, const T& want, bool& received) {
  for (const auto& g : got) {
    received = true;
    const std::string d = compare(g, want);
    if (!d.empty()) return "data not correct: " + d;
  }
  return "";
}

// --- DDS Security per case ------------------------------------------------------------------

dds::Vendor vendor_of(const std::string& name) {
  dds::Vendor v = dds::Vendor::kCyclone;
  dds::parse_vendor(name, v);
  return v;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The files of a case's two sides, from a PKI of its own (its governance names its domain).
struct CaseFiles {
  std::string pub_dir;                    // the peer's --security-dir ("": no certificate)
  std::optional<dds::SecurityFiles> sub;  // the subscriber's
};

CaseFiles case_files(const InteropCase& c, const std::string& dir, int domain) {
  CaseFiles f;
  if (c.security.empty()) return f;
  dds::GovernanceRules rules;
  rules.domain = domain;
  const std::string root = dir + "/pki-" + std::to_string(domain);
  const dds::Pki pki(root, rules);
  const dds::Grants robot3 = dds::grants_of(dds::body_port_spec(robot_key(3), dds::LinkConfig{}));
  const bool stolen_pub = c.security == "write-sense" || c.security == "write-depot-status";
  const auto pub_grants = dds::grants_of(spec_for(c.type, true, c.pub, domain));
  if (c.security == "foreign-ca") {
    dds::Pki(root + "-foreign", rules).issue("interop_pub", vendor_of(c.pub), pub_grants);
    f.pub_dir = root + "-foreign/interop_pub";
  } else if (c.security != "no-certificate") {
    pki.issue("interop_pub", vendor_of(c.pub), stolen_pub ? robot3 : pub_grants);
    f.pub_dir = root + "/interop_pub";
  }
  f.sub = pki.issue("interop_sub", vendor_of(c.sub),
                    c.security == "read-other-sense"
                        ? robot3
                        : dds::grants_of(spec_for(c.type, false, c.sub, domain)));
  const auto now = std::chrono::system_clock::now();
  if (c.security == "expired-certificate")
    pki.identity().issue(dds::initiator_subject("interop_sub", vendor_of(c.sub)),
                         f.sub->certificate, f.sub->private_key, now - std::chrono::hours(3),
                         std::chrono::hours(1));
  if (c.security == "bad-permissions-signature")
    dds::Authority(root, "other_ca", std::chrono::hours(24))
        .sign(read_text(root + "/interop_sub/permissions.xml"), f.sub->permissions);
  return f;
}

// What must happen: the data arrives; or, refused, nothing arrives and the refusal is where the
// case says.
bool refused_publisher(const InteropCase& c) {
  return c.security == "no-certificate" || c.security == "foreign-ca";
}
bool refused_writer(const InteropCase& c) {
  return c.security == "write-sense" || c.security == "write-depot-status";
}
bool refused_at_start(const InteropCase& c) {
  return c.security == "expired-certificate" || c.security == "bad-permissions-signature";
}

// --- one case ---------------------------------------------------------------------------------

// What the subscriber saw.
struct Seen {
  dds::PortStatus status;
  bool received = false;
  std::string wrong;  // the first field that differed
  std::set<std::uint32_t> status_seqs, pheromone_seqs;
  std::string refused;           // the subscriber's port: "entity", "participant" or ""
  std::optional<int> peer_exit;  // the publisher's exit code, if it ended
};

// The subscriber's port, or none when it was refused (what, in `seen`).
std::unique_ptr<dds::Port> open_subscriber(const InteropCase& c, int domain, const CaseFiles& files,
                                           Seen& seen) {
  dds::PortSpec spec = spec_for(c.type, false, c.sub, domain);
  spec.security = files.sub;
  try {
    return dds::make_port(spec);
  } catch (const dds::EntityRefused& e) {
    seen.refused = "entity";
  } catch (const std::runtime_error& e) {
    seen.refused = "participant";
  }
  return nullptr;
}

// One drain: the samples checked field by field against the known ones.
void take(const InteropCase& c, dds::Port& port, Seen& seen) {
  dds::Arrivals a;
  port.drain(a);
  std::string w;
  bool& r = seen.received;
  if (c.type == "Sense") w = check_received(a.senses, sample_sense(), r);
  if (c.type == "Command") w = check_received(a.commands, sample_command(), r);
  if (c.type == "Pheromone") w = check_received(a.pheromones, sample_pheromone(), r);
  if (c.type == "DepotStatus") w = check_received(a.depot_status, sample_status(), r);
  if (c.type == "Pose") w = check_received(a.poses, sample_pose(), r);
  if (c.type == "Clock") w = check_received(a.clocks, sample_clock(), r);
  if (c.type == "RangeFilter") {
    for (const auto& d : a.depot_status) seen.status_seqs.insert(d.seq);
    for (const auto& p : a.pheromones) seen.pheromone_seqs.insert(p.seq);
    r = seen.status_seqs.count(1) && seen.pheromone_seqs.count(11);
  }
  if (!w.empty()) seen.wrong = w;
  seen.status = port.status();
}

// Whether the case's outcome is visible: what must arrive did, or what must be reported was.
bool visible(const InteropCase& c, const Seen& seen) {
  if (refused_writer(c)) return seen.peer_exit.has_value();
  if (refused_publisher(c)) return false;  // nothing must arrive for the whole window
  return c.incompatible ? seen.status.incompatible_qos > 0
                        : seen.received && seen.status.matched_writers > 0;
}

Seen watch_case(const InteropCase& c, int domain, const InteropOptions& o, const CaseFiles& files) {
  Seen seen;
  const auto t0 = SteadyClock::now();
  Supervisor peer;
  if (!refused_at_start(c)) peer.start(peer_spec(c, domain, o.case_timeout_s + 5, files.pub_dir));
  auto port = open_subscriber(c, domain, files, seen);
  if (port && c.type == "RangeFilter") port->set_filter({0, 0}, kRadius + kSlack);
  const double limit = refused_publisher(c) ? o.refused_window_s : o.case_timeout_s;
  const double linger = c.type == "RangeFilter" || c.incompatible ? 2.0 : 0.0;
  std::optional<SteadyClock::time_point> settled;  // when the outcome was first visible
  while (port && std::chrono::duration<double>(SteadyClock::now() - t0).count() < limit) {
    port->wait(std::chrono::milliseconds(20));
    take(c, *port, seen);
    for (const auto& e : peer.reap())
      seen.peer_exit = WIFEXITED(e.status) ? WEXITSTATUS(e.status) : -1;
    if (visible(c, seen) && !settled) settled = SteadyClock::now();
    if (settled && std::chrono::duration<double>(SteadyClock::now() - *settled).count() >= linger)
      break;
  }
  if (port) take(c, *port, seen);
  port.reset();
  peer.teardown(std::chrono::seconds(2));
  return seen;
}

// Passed or not, and what was observed against what was expected.
void judge(InteropCase& c, const Seen& seen) {
  const auto& st = seen.status;
  std::ostringstream d;
  d << "matched writers " << st.matched_writers << ", incompatible QoS " << st.incompatible_qos
    << ", data " << (seen.received ? "received" : "not received");
  if (!seen.refused.empty()) d << ", subscriber's " << seen.refused << " refused";
  if (seen.peer_exit) d << ", publisher exit " << *seen.peer_exit;
  if (refused_at_start(c)) {
    c.passed = seen.refused == "participant";
    d << " (expected: the subscriber's participant refused at start)";
  } else if (c.security == "read-other-sense") {
    c.passed = seen.refused == "entity";
    d << " (expected: robot-3's permissions refuse its reader of robot-7's Sense)";
  } else if (refused_writer(c)) {
    c.passed = seen.peer_exit == kPeerRefused && !seen.received;
    d << " (expected: robot-3's permissions refuse the publisher's writer, no data)";
  } else if (refused_publisher(c)) {
    c.passed = !seen.received && st.matched_writers == 0 && seen.refused.empty();
    d << " (expected: refused at authentication, nothing matched or received in "
      << "the window)";
  } else if (c.incompatible) {
    c.passed = st.incompatible_qos > 0 && !seen.received;
    d << " (expected: incompatible QoS reported, no data)";
  } else if (c.type == "RangeFilter") {
    // DDS-level filters: the far DepotStatus and the pheromone for someone else never arrive; the
    // exact disc test (the links') keeps only the one inside the radius.
    std::set<std::uint32_t> exact;
    for (const auto& [seq, at] : kStatusAt)
      if (seen.status_seqs.count(seq) && within_range(at, {0, 0}, kRadius)) exact.insert(seq);
    c.passed = seen.received && !seen.status_seqs.count(3) && !seen.pheromone_seqs.count(12) &&
               !seen.pheromone_seqs.count(13) && exact == std::set<std::uint32_t>{1};
    d << "; DepotStatus seqs arrived:";
    for (auto s : seen.status_seqs) d << " " << s;
    d << "; Pheromone seqs arrived:";
    for (auto s : seen.pheromone_seqs) d << " " << s;
    d << " (expected: 1 and 11 arrive, 3, 12 and 13 never; 2 arrives or not, the exact test drops "
         "it)";
  } else {
    c.passed =
        seen.received && st.matched_writers > 0 && seen.wrong.empty() && seen.refused.empty();
    if (!seen.wrong.empty()) d << "; " << seen.wrong;
    d << " (expected: matched, data received and correct)";
  }
  c.detail = d.str();
}

void run_case(InteropCase& c, int domain, const InteropOptions& o, const std::string& dir) {
  const auto t0 = SteadyClock::now();
  const Seen seen = watch_case(c, domain, o, case_files(c, dir, domain));
  c.seconds = std::chrono::duration<double>(SteadyClock::now() - t0).count();
  judge(c, seen);
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += ch;
    }
  }
  return o;
}

}  // namespace

namespace {

constexpr const char* kTypes[] = {"Sense", "Command", "Pheromone",  "DepotStatus",
                                  "Pose",  "Clock",   "RangeFilter"};

InteropCase make_case(const std::string& name, const std::string& type, const std::string& pub,
                      const std::string& sub, bool incompatible, const std::string& security) {
  return InteropCase{
      name + " " + pub + "->" + sub, type, pub, sub, incompatible, security, false, "", 0};
}

// Every type securely, then what must be refused: between each pair of vendors, and at start.
void add_secure_cases(std::vector<InteropCase>& cases, const InteropOptions& o) {
  for (const char* type : kTypes)
    for (const auto& pub : o.vendors)
      for (const auto& sub : o.vendors)
        cases.push_back(make_case(std::string("Secure") + type, type, pub, sub, false, "secure"));
  const std::pair<const char*, const char*> refused[] = {{"no-certificate", "DepotStatus"},
                                                         {"foreign-ca", "DepotStatus"},
                                                         {"read-other-sense", "Sense"},
                                                         {"write-sense", "Sense"},
                                                         {"write-depot-status", "DepotStatus"}};
  for (const auto& [security, type] : refused)
    for (const auto& pub : o.vendors)
      for (const auto& sub : o.vendors)
        cases.push_back(
            make_case(std::string("Refused ") + security, type, pub, sub, false, security));
  for (const char* security : {"expired-certificate", "bad-permissions-signature"})
    for (const auto& v : o.vendors)
      cases.push_back(
          make_case(std::string("Refused ") + security, "DepotStatus", v, v, false, security));
}

}  // namespace

std::vector<InteropCase> run_interop(const InteropOptions& o) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("swarm-interop-" + std::to_string(getpid())))
          .string();
  std::filesystem::create_directories(dir);
  dds::NetworkConfig net;
  net.secure = o.secure;  // Cyclone's ACKNACK delay of a secure swarm (docs/security.md)
  dds::export_config(dds::write_config_files(dir, net));
  std::vector<InteropCase> cases;
  for (const char* type : kTypes)
    for (const auto& pub : o.vendors)
      for (const auto& sub : o.vendors) cases.push_back(make_case(type, type, pub, sub, false, ""));
  for (const auto& pub : o.vendors)
    for (const auto& sub : o.vendors)
      cases.push_back(make_case("IncompatibleQos", "DepotStatus", pub, sub, true, ""));
  if (o.secure) add_secure_cases(cases, o);
  // Domains in turn from the base: a case's participants are gone before its domain comes round
  // again. From the default base (20) all stay below the ephemeral range, where a fixed port
  // another socket took at random fails its participant.
  for (std::size_t i = 0; i < cases.size(); ++i)
    run_case(cases[i], o.base_domain + static_cast<int>(i % kInteropDomains), o, dir);
  std::filesystem::remove_all(dir);
  return cases;
}

std::string junit_xml(const std::vector<InteropCase>& cases) {
  int failures = 0;
  double total = 0;
  for (const auto& c : cases) {
    failures += !c.passed;
    total += c.seconds;
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"swarm-interop\" tests=\"" << cases.size() << "\" failures=\"" << failures
    << "\" time=\"" << total << "\">\n";
  x << "  <testsuite name=\"dds-interop\" tests=\"" << cases.size() << "\" failures=\"" << failures
    << "\" time=\"" << total << "\">\n";
  for (const auto& c : cases) {
    const std::string cls = c.incompatible           ? "IncompatibleQos"
                            : c.security.empty()     ? c.type
                            : c.security == "secure" ? "Secure." + c.type
                                                     : "Refused." + c.security;
    x << "    <testcase classname=\"interop." << cls << "\" name=\"" << c.pub << "->" << c.sub
      << "\" time=\"" << c.seconds << "\">\n";
    if (!c.passed) x << "      <failure message=\"" << xml_escape(c.detail) << "\"/>\n";
    x << "      <system-out>" << xml_escape(c.detail) << "</system-out>\n";
    x << "    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

void InteropPeerArgs::add_to(CLI::App& app) {
  app.add_option("--vendor", vendor)->required();
  app.add_option("--type", type)->required();
  app.add_option("--domain", domain)->required();
  app.add_option("--seconds", seconds);
  app.add_flag("--incompatible", incompatible);
  app.add_option("--security-dir", security_dir);
}

std::vector<std::string> InteropPeerArgs::to_argv() const {
  std::vector<std::string> argv{"interop-peer",
                                "--vendor",
                                vendor,
                                "--type",
                                type,
                                "--domain",
                                std::to_string(domain),
                                "--seconds",
                                std::to_string(seconds)};
  if (incompatible) argv.push_back("--incompatible");
  if (!security_dir.empty()) argv.insert(argv.end(), {"--security-dir", security_dir});
  return argv;
}

int interop_peer(const InteropPeerArgs& a) {
  signal(SIGTERM, [](int) { g_peer_stop.store(true); });
  dds::PortSpec spec = spec_for(a.type, true, a.vendor, a.domain);
  spec.best_effort_writers = a.incompatible;
  if (!a.security_dir.empty()) spec.security = dds::security_files_in(a.security_dir);
  std::unique_ptr<dds::Port> port;
  try {
    port = dds::make_port(spec);
  } catch (const dds::EntityRefused& e) {
    std::fprintf(stderr, "interop-peer: refused: %s\n", e.what());
    return kPeerRefused;
  }
  const auto t0 = SteadyClock::now();
  while (!g_peer_stop.load() &&
         std::chrono::duration<double>(SteadyClock::now() - t0).count() < a.seconds) {
    publish_once(*port, a.type);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

}  // namespace swarm::orchestrator
