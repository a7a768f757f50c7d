// `swarm interop`: every message type published by each vendor and received by each vendor, in
// the manner of the OMG dds-rtps interoperability suite: each case has an expected outcome
// (matched and data received and correct; or incompatible QoS reported and no data), and the
// report is JUnit XML. Publishers run as separate processes (`swarm interop-peer`), so that no
// vendor's in-process shortcut hides the wire. Secure cells repeat every type with DDS Security
// (both vendors' builtin plugins, a PKI made per case) and add what the swarm must refuse: a
// publisher without a certificate or with another CA's, robot-3's permissions exceeded, and files
// refused at start.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace swarm::orchestrator {

struct InteropCase {
  std::string name;           // "Pheromone fast->cyclone"
  std::string type;           // Sense, Command, Pheromone, DepotStatus, Pose, Clock, RangeFilter
  std::string pub, sub;       // vendors
  bool incompatible = false;  // expect incompatible QoS, no data
  // "": no DDS Security. "secure": both sides secure, the data must arrive. What must be
  // refused: "no-certificate", "foreign-ca" (a publisher with files of CAs of its own),
  // "read-other-sense", "write-sense", "write-depot-status" (robot-3's permissions used beyond
  // their grants), "expired-certificate", "bad-permissions-signature" (a subscriber refused at
  // start).
  std::string security;
  bool passed = false;
  std::string detail;  // what was observed
  double seconds = 0;
};

// How many domains the cases take in turn, from InteropOptions::base_domain.
inline constexpr int kInteropDomains = 5;

struct InteropOptions {
  int base_domain = 20;  // the first of kInteropDomains
  double case_timeout_s = 15;
  std::vector<std::string> vendors = {"fast", "cyclone"};
  bool secure = true;  // also the secure cells
  double refused_window_s =
      4;  // how long a refused publisher is watched for data (3x a secure match)
};

// Runs the matrix; every case is filled in.
std::vector<InteropCase> run_interop(const InteropOptions& o);
std::string junit_xml(const std::vector<InteropCase>& cases);

// The publisher side of one case, in its own process (`swarm interop-peer`): writes the case's
// samples until stopped or `seconds` pass.
struct InteropPeerArgs {
  std::string vendor;  // fast | cyclone
  std::string type;    // Sense, Command, ..., RangeFilter
  int domain = 0;
  double seconds = 30;
  bool incompatible = false;  // best-effort writers: the reader must report incompatible QoS
  std::string security_dir;   // DDS Security on with these files ("": off)
  void add_to(CLI::App& app);
  std::vector<std::string> to_argv() const;  // after the executable: "interop-peer", flags
};
// Exits kPeerRefused when its writer is refused (DDS Security's access control).
int interop_peer(const InteropPeerArgs& a);
inline constexpr int kPeerRefused = 3;

}  // namespace swarm::orchestrator
