// DDS configuration files the launcher writes for its processes: a Fast DDS XML profile and a
// Cyclone DDS XML config, loopback-only by default, and the environment that points at them.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace swarm::transport::dds {

inline constexpr int kSlowHeartbeatParticipants = 64;
// A leaf's announcement period, s (NetworkConfig::announce_s): 2 s, and 5 s in swarms of more
// than kSlowHeartbeatParticipants, where 200 robots x 17 hubs would send 1,700 a second at 2 s.
inline int leaf_announce_s(int participants) {
  return participants > kSlowHeartbeatParticipants ? 5 : 2;
}

struct NetworkConfig {
  std::string interface_address = "127.0.0.1";  // the only interface DDS may use
  bool multicast = true;                        // discovery by multicast on that interface
  // Cyclone: multicast for data and endpoint discovery too. Much cheaper with hundreds of
  // participants (one packet per sample instead of one per reader), but Debian's Fast DDS 2.9
  // aborts (a statistics assertion) when it sends to a Cyclone multicast locator: only for
  // swarms without Fast DDS participants.
  bool multicast_data = false;
  std::vector<std::string> unicast_peers;  // with multicast off: where to look for peers
  int participants_per_host = 64;          // unicast: port range probed per peer
  // >= 0: this participant's fixed index (its ports), and it announces itself by unicast only to
  // `peer_indices` on interface_address (ports of `domain`): a participant then meets only the
  // participants it or they name, not everyone.
  int participant_index = -1;
  int domain = 0;
  std::vector<int> peer_indices;
  // The Fast DDS profile's peers when they differ from `peer_indices`. Fast DDS 2.9 re-sends its
  // announcement to every initial peer each time it discovers a participant, and a reader that
  // hears of a writer before the writer's participant hears of it sends that writer an ACKNACK
  // every 70 ms until it does: hubs that announced to 200 robots were flooded by them (3.4 of 4.8
  // million datagrams dropped at full sockets in the first minute). Hubs then name only hubs.
  std::optional<std::vector<int>> fast_peer_indices;
  // > 0: this participant repeats its announcement every `announce_s` seconds, whatever the
  // swarm's size. For leaves (robots, the rogue), which announce only to hubs: a Fast DDS hub
  // names only hubs, so a leaf's announcement sent before the hub listened is lost, and nothing
  // moves until the next one (20 s, 60 s in large swarms, before). Its cost is leaves x hubs
  // datagrams per period.
  int announce_s = 0;
  // >= 0 (Fast DDS only): discovery through a Fast DDS Discovery Server, the participant of this
  // index, instead of SPDP; each other participant is its client and learns from it only of the
  // participants it shares topics with. Cyclone does not speak the protocol.
  int fast_server_index = -1;
  // Participants in the whole swarm. Beyond kSlowHeartbeatParticipants, Cyclone's writers
  // heartbeat every 4 s instead of every 100 ms: discovery of a hundred participants otherwise
  // drowns in heartbeats, at the cost of slower repair of a lost sample (liveliness leases under
  // emulated loss need 2 s or more in such swarms).
  int participants = 0;
  // Socket buffers: discovery of hundreds of participants arrives in bursts that overflow the
  // kernel's 208 KiB default and then retransmit for minutes (capped by net.core.rmem_max).
  int socket_buffer_bytes = 4 << 20;
  // Cyclone's repair (PortSpec::repair_period for Fast DDS): > 0, its writers heartbeat this often
  // while a reader has not acknowledged, and readers NACK a gap as soon as a heartbeat shows it;
  // 0: Cyclone's defaults (100 ms). Not beyond kSlowHeartbeatParticipants (4 s there).
  int repair_ms = 0;
  // RTPS port mapping, the same for both vendors: the standard domain gain of 250 leaves room
  // for only 120 participants per domain and address; 1000 fits about 490 (domains 0 to 57).
  int domain_gain = 1000;
  // DDS Security on. Cyclone then delays a reader's pre-emptive ACKNACK to a newly matched writer
  // by 500 ms instead of 10: sent at 10 ms, the ACKNACK, encrypted, can share a datagram with
  // the handshake's last message to a Fast DDS participant, which cannot decrypt it yet, drops
  // the rest of the datagram with it, and the pair never authenticates (docs/security.md).
  bool secure = false;
};

// Writes `dir`/fastdds.xml and `dir`/cyclonedds.xml; returns their paths.
struct ConfigFiles {
  std::string fast_profile;
  std::string cyclone_config;
};
ConfigFiles write_config_files(const std::string& dir, const NetworkConfig& net);

std::string fast_profile_xml(const NetworkConfig& net);
// Participants per domain and address that the port mapping allows.
int max_participants(const NetworkConfig& net);
// The largest domain id whose ports stay below 65536.
int max_domain(const NetworkConfig& net);
// The unicast discovery (metatraffic) port of a participant index in a domain.
int discovery_port(const NetworkConfig& net, int domain, int participant_index);
std::string cyclone_config_xml(const NetworkConfig& net);
// The first fixed UDP port of `domain` that another socket on net.interface_address holds
// (discovery and data ports of `participants` indices), or 0 when all are free. A second swarm on
// the same domain holds exactly these.
int taken_port(const NetworkConfig& net, int domain, int participants);

// FASTRTPS_DEFAULT_PROFILES_FILE and CYCLONEDDS_URI, for this process and its children.
void export_config(const ConfigFiles& files);
// The same two as NAME=VALUE, for one child's environment.
std::vector<std::string> config_env(const ConfigFiles& files);

}  // namespace swarm::transport::dds
