#include "orchestrator/experiment_shards.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/scenario.hpp"
#include "core/sha256.hpp"

namespace swarm::orchestrator {
namespace {

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return sha256_hex(bytes);
}

// Each shard's manifest differs from the others' in its index only.
ShardManifest but_index(ShardManifest m) {
  m.shard.index = 0;
  return m;
}

std::string what_differs(const ShardManifest& a, const ShardManifest& b) {
  if (a.experiment != b.experiment) return "is of " + a.experiment + ", not " + b.experiment;
  if (a.shard.count != b.shard.count)
    return "is one of " + std::to_string(a.shard.count) + " shards, not " +
           std::to_string(b.shard.count);
  if (a.replicates != b.replicates || a.seed != b.seed)
    return "has " + std::to_string(a.replicates) + " replicates from seed " +
           std::to_string(a.seed) + ", not " + std::to_string(b.replicates) + " from " +
           std::to_string(b.seed);
  if (a.cells != b.cells) return "has other cells (another --series or --traffic-rules?)";
  if (a.cells_sha256 != b.cells_sha256) return "ran other scenarios or parameters";
  if (a.binary_sha256 != b.binary_sha256) return "was run by another swarm binary";
  return "";
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    const unsigned long k = std::stoul(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("");
    const std::string rest = text.substr(slash + 1);
    const unsigned long n = std::stoul(rest, &used);
    if (used != rest.size() || k < 1 || k > n || n > 1000000) throw std::invalid_argument("");
    return {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(n)};
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard '" + text + "': K/N with 1 <= K <= N, e.g. 2/8");
  }
}

ShardManifest shard_manifest(const Experiment& e, const ExperimentOptions& o) {
  ShardManifest m{e.name, o.shard, o.replicates, o.seed, {}, "", ""};
  std::string cells;
  for (const Cell& c : e.cells) {
    m.cells.push_back(c.label);
    cells += c.label + "\n" + to_yaml(c.scenario) + "\n";
  }
  m.cells_sha256 = sha256_hex(cells);
  m.binary_sha256 = file_sha256("/proc/self/exe");
  return m;
}

void write_shard_manifest(const Experiment& e, const ExperimentOptions& o) {
  const ShardManifest m = shard_manifest(e, o);
  const nlohmann::json j{{"experiment", m.experiment},
                         {"shard", m.shard.index},
                         {"of", m.shard.count},
                         {"replicates", m.replicates},
                         {"seed", m.seed},
                         {"cells", m.cells},
                         {"cells_sha256", m.cells_sha256},
                         {"binary_sha256", m.binary_sha256}};
  std::ofstream(std::filesystem::path(o.out_dir) / "shard.json") << j.dump(2) << "\n";
}

ShardManifest read_shard_manifest(const std::string& dir) {
  const auto path = std::filesystem::path(dir) / "shard.json";
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument(path.string() + " is missing: " + dir +
                                " is not the folder of a swarm experiment --shard run");
  try {
    const auto j = nlohmann::json::parse(in);
    return {j.at("experiment").get<std::string>(),
            {j.at("shard").get<std::uint32_t>(), j.at("of").get<std::uint32_t>()},
            j.at("replicates").get<std::uint32_t>(),
            j.at("seed").get<std::uint64_t>(),
            j.at("cells").get<std::vector<std::string>>(),
            j.at("cells_sha256").get<std::string>(),
            j.at("binary_sha256").get<std::string>()};
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path.string() + " is not a shard manifest: " + e.what());
  }
}

ShardManifest check_shards(const Experiment& e, const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::invalid_argument("--merge: no shard folders given");
  std::vector<ShardManifest> m;
  for (const auto& d : dirs) m.push_back(read_shard_manifest(d));
  ExperimentOptions o;
  o.replicates = m[0].replicates;
  o.seed = m[0].seed;
  o.shard = m[0].shard;
  const ShardManifest mine = shard_manifest(e, o);
  std::vector<std::string> seen(m[0].shard.count);
  for (std::size_t k = 0; k < m.size(); ++k) {
    const std::string diff = what_differs(but_index(m[k]), but_index(mine));
    if (!diff.empty()) throw std::invalid_argument("--merge: " + dirs[k] + " " + diff);
    std::string& first = seen[m[k].shard.index - 1];
    if (!first.empty())
      throw std::invalid_argument("--merge: " + dirs[k] + " and " + first + " are both shard " +
                                  std::to_string(m[k].shard.index) + " of " +
                                  std::to_string(m[k].shard.count));
    first = dirs[k];
  }
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (seen[i].empty())
      throw std::invalid_argument("--merge: shard " + std::to_string(i + 1) + " of " +
                                  std::to_string(seen.size()) + " is missing");
  return m[0];
}

}  // namespace swarm::orchestrator
