// Hosts on one machine: network namespaces joined by a router of our own. Each host namespace
// gets a TUN interface (10.231.0.N/24) whose packets this process forwards to the others, with
// the delay, jitter, loss and duplication of tc netem and partitions applied on the way: the
// kernels here have no sch_netem, and a router we own also counts what it did to each packet.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "core/faults.hpp"

namespace swarm::orchestrator {

class Netns {
 public:
  // Creates `hosts` namespaces named swarm-TAG-hN and starts the router; throws with a clear
  // message when this cannot work here (not root, no /dev/net/tun, no iproute2).
  Netns(int hosts, const std::string& tag, std::uint64_t seed);
  ~Netns();  // stops the router, deletes every namespace it made
  Netns(const Netns&) = delete;
  Netns& operator=(const Netns&) = delete;

  int hosts() const { return static_cast<int>(hosts_.size()); }
  const std::string& name(int host) const;
  std::string address(int host) const { return address_of(host); }
  static std::string address_of(int host);  // 10.231.0.(host + 1)
  // An fd of the host's namespace, for setns() in a child between fork and exec.
  int fd(int host) const;

  // netem on a host's egress (every packet it sends to another host), -1: every host.
  void set_netem(int host, const Netem& n);
  // Cut a host off (both directions), or heal it; -1: every host.
  void set_partition(int host, bool cut);
  nlohmann::json stats() const;  // per host: sent, delivered, lost, partitioned, duplicated

 private:
  struct Host;
  void route();
  std::vector<std::unique_ptr<Host>> hosts_;
  std::mutex mu_;
  std::atomic<bool> stop_{false};
  std::thread router_;
  std::uint64_t rng_;
};

}  // namespace swarm::orchestrator
