// What a shard of an experiment writes beside its runs.csv (shard.json), and what a merge
// checks of the shards it is given.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "orchestrator/experiment.hpp"

namespace swarm::orchestrator {

struct ShardManifest {
  std::string experiment;
  Shard shard;
  std::uint32_t replicates = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> cells;  // labels, in order
  std::string cells_sha256;        // of every cell's label and scenario (as YAML)
  std::string binary_sha256;       // of the swarm binary that ran it
  bool operator==(const ShardManifest&) const = default;
};

// This binary's manifest of shard o.shard of `e`.
ShardManifest shard_manifest(const Experiment& e, const ExperimentOptions& o);
// out_dir/shard.json.
void write_shard_manifest(const Experiment& e, const ExperimentOptions& o);
// dir/shard.json; std::invalid_argument naming the file when it is missing or not a manifest.
ShardManifest read_shard_manifest(const std::string& dir);
// The shards' manifests, checked against each other and against what this binary would run
// (`e` with the shards' replicates and seed): the first shard's, or std::invalid_argument
// naming the folder and what differs, or which shard is missing or given twice.
ShardManifest check_shards(const Experiment& e, const std::vector<std::string>& dirs);

}  // namespace swarm::orchestrator
