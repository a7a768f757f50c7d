// `swarm interop`: every message type published by each vendor and received by each vendor, in
// the manner of the OMG dds-rtps interoperability suite: each case has an expected outcome
// (matched and data received and correct; or incompatible QoS reported and no data), and the
// report is JUnit XML. Publishers run as separate processes (`swarm interop-peer`), so that no
// vendor's in-process shortcut hides the wire.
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
  bool passed = false;
  std::string detail;  // what was observed
  double seconds = 0;
};

struct InteropOptions {
  int base_domain = 20;
  double case_timeout_s = 15;
  std::vector<std::string> vendors = {"fast", "cyclone"};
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
  void add_to(CLI::App& app);
  std::vector<std::string> to_argv() const;  // after the executable: "interop-peer", flags
};
int interop_peer(const InteropPeerArgs& a);

}  // namespace swarm::orchestrator
