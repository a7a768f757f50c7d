// Discovery where no address is known before a process starts (a Docker Swarm task is given its
// address when it is scheduled, on whichever host): the process finds its own interface by the
// swarm network's subnet, and its peers by host name, then writes its DDS configuration itself.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "transport/dds/config.hpp"
#include "transport/dds/process_args.hpp"

namespace swarm::transport::dds {

struct NamedNetwork {
  std::string subnet;               // "a.b.c.d/n": this process's interface is the one inside it
  std::vector<std::string> hubs;    // the world and the depots, by host name
  std::vector<std::string> robots;  // by host name
  bool secure = false;              // NetworkConfig::secure
};

// As JSON (the file `swarm compose --stack` writes and --dds-network reads).
std::string to_json_text(const NamedNetwork& n);
// Throws std::runtime_error naming what is missing or malformed.
NamedNetwork named_network_from_json(const std::string& text);

// Whom a process announces itself to, as the launcher scopes discovery (launch_plan.cpp): a
// robot the hubs; a Cyclone hub everyone; a Fast DDS hub the other hubs (config.hpp,
// fast_peer_indices), or everyone where there is no other hub.
std::vector<std::string> peers_of(const NamedNetwork& n, Role role, Vendor vendor,
                                  const std::string& self);

// The prefix length of "a.b.c.d/n"; throws std::runtime_error naming it when it is not one
// (n from 8 to 30).
int subnet_bits(const std::string& subnet);

// This host's IPv4 address inside `subnet`, or "" when no interface has one. Throws
// std::runtime_error when `subnet` is not a.b.c.d/n.
std::string address_in_subnet(const std::string& subnet);

// Names to IPv4 addresses, retried every half second until all resolve or `wait` has passed.
struct Resolved {
  std::vector<std::string> addresses;  // of the names that resolved, in their order
  std::vector<std::string> missing;    // the names that did not
};
Resolved resolve_names(const std::vector<std::string>& names, std::chrono::milliseconds wait);

// This process's configuration from the named network: its address, its peers' (waiting for
// their names up to `wait`; a peer not found by then is left to find this one), the swarm's
// size. Throws std::runtime_error when no interface is in the subnet.
NetworkConfig resolve_network(const NamedNetwork& n, Role role, Vendor vendor,
                              const std::string& self, std::chrono::milliseconds wait);

// --dds-network (nothing without it): reads the file, resolves, writes the configuration into a
// folder of its own and points this process's DDS vendors at it (export_config); the folder goes
// with the object.
class NamedNetworkFiles {
 public:
  NamedNetworkFiles(const ProcessArgs& a, const std::string& self);
  ~NamedNetworkFiles();
  NamedNetworkFiles(const NamedNetworkFiles&) = delete;
  NamedNetworkFiles& operator=(const NamedNetworkFiles&) = delete;

 private:
  std::string dir_;
};

}  // namespace swarm::transport::dds
