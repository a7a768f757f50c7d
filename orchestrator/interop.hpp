// `swarm interop`: every message type published by each vendor and received by each vendor, in
// the manner of the OMG dds-rtps interoperability suite: each case has an expected outcome
// (matched and data received and correct; or incompatible QoS reported and no data), and the
// report is JUnit XML. Publishers run as separate processes (`swarm interop-peer`), so that no
// vendor's in-process shortcut hides the wire.
#pragma once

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

// The publisher side of one case, in its own process: writes the case's samples until killed
// or `seconds` pass.
int interop_peer(const std::string& vendor, const std::string& type, int domain, bool incompatible,
                 double seconds);

}  // namespace swarm::orchestrator
