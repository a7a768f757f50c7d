#include "transport/dds/named_network.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netdb.h>
#include <netinet/in.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

namespace swarm::transport::dds {
namespace {

struct Subnet {
  std::uint32_t network = 0, mask = 0;  // host order
};

Subnet parse_subnet(const std::string& text) {
  const auto slash = text.find('/');
  in_addr a{};
  const std::string bits = slash == std::string::npos ? "" : text.substr(slash + 1);
  char* end = nullptr;
  const long n = bits.empty() ? -1 : std::strtol(bits.c_str(), &end, 10);
  if (slash == std::string::npos || inet_pton(AF_INET, text.substr(0, slash).c_str(), &a) != 1 ||
      *end != '\0' || n < 8 || n > 30)
    throw std::runtime_error("subnet '" + text + "' is not a.b.c.d/n with n from 8 to 30");
  Subnet s;
  s.mask = ~std::uint32_t{0} << (32 - n);
  s.network = ntohl(a.s_addr) & s.mask;
  return s;
}

std::string resolve_one(const std::string& name) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(name.c_str(), nullptr, &hints, &found) != 0 || found == nullptr) return "";
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(found->ai_addr)->sin_addr, text, sizeof text);
  freeaddrinfo(found);
  return text;
}

std::vector<std::string> strings_at(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_array())
    throw std::runtime_error(std::string("named network: '") + key + "' is not a list");
  std::vector<std::string> out;
  for (const auto& v : j[key]) {
    if (!v.is_string() || v.get<std::string>().empty())
      throw std::runtime_error(std::string("named network: '") + key +
                               "' holds something that is not a host name");
    out.push_back(v.get<std::string>());
  }
  return out;
}

}  // namespace

std::string to_json_text(const NamedNetwork& n) {
  return nlohmann::json{
      {"subnet", n.subnet}, {"hubs", n.hubs}, {"robots", n.robots}, {"secure", n.secure}}
      .dump(1);
}

NamedNetwork named_network_from_json(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object()) throw std::runtime_error("named network: not a JSON object");
  if (!j.contains("subnet") || !j["subnet"].is_string())
    throw std::runtime_error("named network: no 'subnet'");
  NamedNetwork n;
  n.subnet = j["subnet"].get<std::string>();
  parse_subnet(n.subnet);
  n.hubs = strings_at(j, "hubs");
  n.robots = strings_at(j, "robots");
  n.secure = j.value("secure", false);
  if (n.hubs.empty()) throw std::runtime_error("named network: 'hubs' is empty (no world)");
  return n;
}

std::vector<std::string> peers_of(const NamedNetwork& n, Role role, Vendor vendor,
                                  const std::string& self) {
  std::vector<std::string> peers;
  auto add = [&](const std::vector<std::string>& names) {
    for (const auto& name : names)
      if (name != self) peers.push_back(name);
  };
  add(n.hubs);
  const bool fast_hub = role != Role::kRobot && vendor == Vendor::kFast && !peers.empty();
  if (role != Role::kRobot && !fast_hub) add(n.robots);
  return peers;
}

int subnet_bits(const std::string& subnet) {
  const Subnet s = parse_subnet(subnet);
  return 32 - __builtin_popcount(~s.mask);
}

std::string address_in_subnet(const std::string& subnet) {
  const Subnet s = parse_subnet(subnet);
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return "";
  std::string found;
  for (const ifaddrs* i = list; i != nullptr && found.empty(); i = i->ifa_next) {
    if (i->ifa_addr == nullptr || i->ifa_addr->sa_family != AF_INET) continue;
    const auto* a = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
    if ((ntohl(a->sin_addr.s_addr) & s.mask) != s.network) continue;
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &a->sin_addr, text, sizeof text);
    found = text;
  }
  freeifaddrs(list);
  return found;
}

Resolved resolve_names(const std::vector<std::string>& names, std::chrono::milliseconds wait) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + wait;
  auto next_note = Clock::now() + std::chrono::seconds(5);
  std::vector<std::string> addresses(names.size());
  while (true) {
    Resolved r;
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (addresses[k].empty()) addresses[k] = resolve_one(names[k]);
      if (addresses[k].empty()) r.missing.push_back(names[k]);
    }
    if (r.missing.empty() || Clock::now() >= deadline) {
      for (const auto& a : addresses)
        if (!a.empty()) r.addresses.push_back(a);
      return r;
    }
    if (Clock::now() >= next_note) {  // tasks of a stack start over many seconds
      spdlog::info("named network: waiting for {} of {} peer names (first: {})", r.missing.size(),
                   names.size(), r.missing.front());
      next_note += std::chrono::seconds(5);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

NetworkConfig resolve_network(const NamedNetwork& n, Role role, Vendor vendor,
                              const std::string& self, std::chrono::milliseconds wait) {
  NetworkConfig cfg;
  cfg.interface_address = address_in_subnet(n.subnet);
  if (cfg.interface_address.empty())
    throw std::runtime_error("named network: no interface of this host is in " + n.subnet);
  const auto peers = resolve_names(peers_of(n, role, vendor, self), wait);
  if (!peers.missing.empty())
    spdlog::warn("named network: {} peer names did not resolve (first: {}); they must find us",
                 peers.missing.size(), peers.missing.front());
  cfg.multicast = false;  // multicast does not cross an overlay network
  cfg.unicast_peers = peers.addresses;
  cfg.participants_per_host = 4;  // one participant per task: index 0, a few ports probed
  cfg.participants = static_cast<int>(n.hubs.size() + n.robots.size());
  if (role == Role::kRobot) cfg.announce_s = leaf_announce_s(cfg.participants);  // hubs may not
  cfg.secure = n.secure;
  spdlog::info("named network: {} on {}, {} peers", self, cfg.interface_address,
               cfg.unicast_peers.size());
  return cfg;
}

NamedNetworkFiles::NamedNetworkFiles(const ProcessArgs& a, const std::string& self) {
  if (a.network.empty()) return;
  std::ifstream in(a.network);
  if (!in) throw std::runtime_error("--dds-network: cannot read " + a.network);
  const NamedNetwork n = named_network_from_json(
      std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  const auto cfg =
      resolve_network(n, a.role, a.vendor, self, std::chrono::seconds(a.ready_timeout_s) / 2);
  dir_ = (std::filesystem::temp_directory_path() /
          ("swarm-dds-" + self + "-" + std::to_string(getpid())))
             .string();
  std::filesystem::create_directories(dir_);
  export_config(write_config_files(dir_, cfg));
}

NamedNetworkFiles::~NamedNetworkFiles() {
  if (dir_.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

}  // namespace swarm::transport::dds
