// The scenario model: YAML parsed onto the Protobuf schema (proto/scenario.proto), defaults,
// command-line overrides and validation that names every bad field.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "proto/scenario.pb.h"

namespace swarm {

using Scenario = scenario::Scenario;

// A scenario that cannot run; what() lists every problem, one per line, each naming its field.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// The values every field takes when a file does not set it (documented in docs/scenario.md).
Scenario default_scenario();

// Parses YAML onto the defaults. Unknown fields, wrong types and malformed YAML throw
// ScenarioError with the field path and line. `origin` names the source in messages.
Scenario parse_scenario_yaml(const std::string& text, const std::string& origin);
Scenario load_scenario_file(const std::string& path);
// Replaces the scenario's parameter sets by the *.yaml files of `folder` (parameter_table).
void load_parameter_table(Scenario& s, const std::string& folder);

// Flags of `swarm run` that override the file.
struct Overrides {
  std::optional<std::string> algorithm;
  std::optional<std::string> distribution;
  std::optional<std::uint32_t> robots;
  std::optional<std::uint32_t> depots;
  std::optional<double> duration_s;
  std::optional<std::uint64_t> seed;
  std::optional<std::uint32_t> replicates;
  bool ideal_transport = false;  // MPFA*, MPFA_T*: delivery depots pass through everything
  bool traffic_rules = false;    // solid delivery depots start on their lanes and queue in them
};
// Throws ScenarioError for an unknown algorithm or distribution name.
void apply_overrides(Scenario& s, const Overrides& o);

// Every impossible value, each naming its field; empty when the scenario can run.
std::vector<std::string> validate(const Scenario& s);
// validate() and throw ScenarioError when anything is wrong.
void check(const Scenario& s);

// ch. 6: how far from the centre of a zone of `zone_radius` delivery depots dock (the world's
// reach for loading and unloading is this plus the lane offset and a margin).
double transport_dock_distance(const Scenario& s, double zone_radius);
double transport_reach(const Scenario& s, double zone_radius);

// The 7 parameters in effect: the file's values over the cell's parameter set (if the
// scenario has one for its algorithm and distribution) over the algorithm's shipped set.
ForagingParams foraging_params(const Scenario& s);

std::string algorithm_name(scenario::Algorithm a);
std::string distribution_name(scenario::Distribution d);
std::optional<scenario::Algorithm> parse_algorithm(const std::string& name);
std::optional<scenario::Distribution> parse_distribution(const std::string& name);
std::vector<std::string> algorithm_names();
std::vector<std::string> distribution_names();

// The scenario with the parameters in effect written into it (the algorithm's shipped set
// where the file gives none).
Scenario with_effective_parameters(const Scenario& s);

// The scenario as YAML, every field written (what a run actually used).
std::string to_yaml(const Scenario& s);

}  // namespace swarm

namespace swarm {

// One tier of a clustered layout: `count` square-ish grids of `size` resources, `columns` wide.
struct ClusterTier {
  std::uint32_t count = 0;
  std::uint32_t size = 0;
  std::uint32_t columns = 0;
};
// The tiers in effect: the file's list, or the dissertation's preset for the resource count.
// Empty for random distributions and when no preset fits (validate() reports that).
std::vector<ClusterTier> effective_clusters(const Scenario& s);

}  // namespace swarm
