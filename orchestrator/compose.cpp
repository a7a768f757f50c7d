#include "orchestrator/compose.hpp"

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/layout.hpp"
#include "core/messages.hpp"
#include "orchestrator/launch.hpp"
#include "transport/dds/config.hpp"
#include "transport/dds/named_network.hpp"
#include "transport/dds/process_args.hpp"
#include "transport/dds/security.hpp"

namespace swarm::orchestrator {
namespace fs = std::filesystem;

namespace {

namespace dds = transport::dds;

struct Service {
  std::string name, ip;
  dds::ProcessArgs args;
};

constexpr const char* kSecurityMount = "/run/security";  // a container's own security folder
// A stack's files every task reads, as Docker configs (copied to whichever node runs it).
constexpr const char* kStackScenario = "/etc/swarm/scenario.yaml";
constexpr const char* kStackNetwork = "/etc/swarm/network.json";
// A stack's PKI: Docker secrets, mounted in /run/secrets of the tasks that name them.
constexpr const char* kStackSecrets = "/run/secrets";
constexpr std::array<const char*, 3> kSharedSecrets{"identity_ca.pem", "permissions_ca.pem",
                                                    "governance.p7s"};
constexpr std::array<const char*, 3> kOwnSecrets{"cert.pem", "key.pem", "permissions.p7s"};

// "governance.p7s" -> "governance", the secret's name in the stack.
std::string secret_name(const std::string& owner, const std::string& file) {
  const std::string stem = file.substr(0, file.find('.'));
  return owner.empty() ? stem : owner + "-" + stem;
}

// The subnet's first three octets ("10.77.0."), once the options and the scenario are checked.
std::string subnet_prefix(const Scenario& scenario, const ComposeOptions& o, const Layout& layout) {
  std::vector<std::string> problems;
  const auto slash = o.subnet.find('/');
  const std::string net = o.subnet.substr(0, slash);
  const auto last_dot = net.rfind('.');
  if (slash == std::string::npos || o.subnet.substr(slash) != "/24" ||
      last_dot == std::string::npos || net.substr(last_dot) != ".0")
    problems.push_back("--subnet: '" + o.subnet + "' is not an a.b.c.0/24 network");
  if (scenario.faults_size() > 0)
    problems.push_back(
        "faults: a compose run has no fault schedule; use docker kill/stop (or swarm launch)");
  if (layout.robots.size() > 150 || layout.depots.size() > 80)
    problems.push_back(
        "robots.count / depots.count: a /24 network holds at most 150 robots and 80 depots");
  if (!problems.empty()) throw ScenarioError(problems);
  return net.substr(0, last_dot + 1);
}

// The world at .10, depots from .20, robots from .100 (a stack: no fixed addresses, prefix "");
// `slot` (world, robots, depots) fixes each one's vendor in a mixed swarm.
std::vector<Service> plan_services(const ComposeOptions& o, const Layout& layout,
                                   const std::string& prefix) {
  auto ip = [&prefix](int host) { return prefix.empty() ? "" : prefix + std::to_string(host); };
  auto args_of = [&](dds::Role role, std::size_t slot) {
    auto a = dds::ProcessArgs::of(role);
    a.vendor = vendor_of(o.vendor, slot);
    a.mode = o.mode;
    a.scenario = o.stack ? kStackScenario : "/run/swarm/scenario.yaml";
    if (o.stack) a.network = kStackNetwork;
    a.domain = o.domain;
    a.ready_timeout_s = role == dds::Role::kWorld ? o.ready_timeout_s : o.ready_timeout_s + 30;
    if (o.secure) a.security_dir = o.stack ? kStackSecrets : kSecurityMount;
    return a;
  };
  std::vector<Service> services;
  std::size_t k = 0;
  auto world = args_of(dds::Role::kWorld, k++);
  world.result = "/run/swarm/result.json";
  world.events = "/run/swarm/events.log";
  services.push_back({"world", ip(10), world});
  for (std::uint32_t i = 0; i < layout.robots.size(); ++i) {
    auto robot = args_of(dds::Role::kRobot, k++);
    robot.index = i;
    services.push_back({body_name(robot_key(i)), ip(100 + static_cast<int>(i)), robot});
  }
  for (std::uint32_t j = 0; j < layout.depots.size(); ++j) {
    auto depot = args_of(dds::Role::kDepot, k++);
    depot.index = j;
    services.push_back({body_name(depot_key(j)), ip(20 + static_cast<int>(j)), depot});
  }
  return services;
}

// Each container has one address and one participant; multicast does not cross a compose
// network reliably, so discovery is unicast to every service's address.
void write_dds_configs(const fs::path& run, const std::vector<Service>& services, bool secure) {
  std::vector<std::string> peers;
  for (const auto& s : services) peers.push_back(s.ip);
  for (const auto& s : services) {
    dds::NetworkConfig cfg;
    cfg.interface_address = s.ip;
    cfg.multicast = false;
    cfg.unicast_peers = peers;
    cfg.participants_per_host = 4;
    cfg.participants = static_cast<int>(services.size());
    cfg.secure = secure;
    fs::create_directories(run / "dds" / s.name);
    dds::write_config_files((run / "dds" / s.name).string(), cfg);
  }
}

// A service's name, image, host name and command: the same in a compose file and a stack.
void write_service_head(std::ostream& y, const Service& s, const ComposeOptions& o) {
  y << "  " << s.name << ":\n"
    << "    image: " << o.image << "\n"
    << "    hostname: " << s.name << "\n"
    << "    command: [\"" << dds::executable_of(s.args.role) << "\"";
  for (const auto& a : s.args.to_argv()) y << ", \"" << a << "\"";
  y << "]\n";
}

void write_service(std::ostream& y, const Service& s, const ComposeOptions& o) {
  write_service_head(y, s, o);
  y << "    environment:\n"
    << "      FASTRTPS_DEFAULT_PROFILES_FILE: /run/swarm/dds/" << s.name << "/fastdds.xml\n"
    << "      CYCLONEDDS_URI: file:///run/swarm/dds/" << s.name << "/cyclonedds.xml\n"
    << "    volumes: [\"./run:/run/swarm\"";
  if (o.secure) y << ", \"./security/" << s.name << ":" << kSecurityMount << ":ro\"";
  y << "]\n"
    << "    networks:\n      swarm:\n        ipv4_address: " << s.ip << "\n"
    << "    init: true\n"
    << "    stop_grace_period: 5s\n"
    << "    restart: \"no\"\n";
}

std::string compose_yaml(const Scenario& scenario, const ComposeOptions& o,
                         const std::vector<Service>& services) {
  std::ostringstream y;
  y << "# Written by `swarm compose` for scenario '" << scenario.name() << "' (" << services.size()
    << " services, vendor " << vendor_mix_name(o.vendor) << ", " << dds::mode_name(o.mode) << ").\n"
    << "# Build the image first (docker/build-image.sh), then: docker-compose -f "
       "docker-compose.yml up\n"
    << "# The world writes run/result.json and run/events.log; docker/compose.md explains the "
       "layout.\n"
    << "version: \"2.4\"\n"
    << "networks:\n  swarm:\n    driver: bridge\n    ipam:\n      config:\n        - subnet: "
    << o.subnet << "\n"
    << "services:\n";
  for (const auto& s : services) write_service(y, s, o);
  return y.str();
}

// The run's PKI in `dir`/security/, one folder per service granting what its links create.
void write_security(const Scenario& s, const ComposeOptions& o,
                    const std::vector<Service>& services, const fs::path& dir) {
  std::vector<BodyKey> bodies;
  for (const auto& v : services)
    if (v.args.role == dds::Role::kRobot) bodies.push_back(robot_key(v.args.index));
  for (const auto& v : services)
    if (v.args.role == dds::Role::kDepot) bodies.push_back(depot_key(v.args.index));
  const dds::Pki pki((dir / "security").string(), dds::governance_rules(s, o.domain));
  for (const auto& v : services)
    pki.issue(v.name, v.args.vendor, dds::grants_of(dds::port_spec_of(s, v.args, bodies)));
}

// A stack's options, checked: where a compose file has fixed addresses, a stack has a subnet
// large enough for every task (the overlay's own addresses, a few, come from it too).
void check_stack(const Scenario& scenario, const ComposeOptions& o, std::size_t services) {
  std::vector<std::string> problems;
  try {
    const int bits = dds::subnet_bits(o.subnet);
    if ((std::uint64_t{1} << (32 - bits)) < services + 16)
      problems.push_back("--subnet: " + o.subnet + " has too few addresses for " +
                         std::to_string(services) + " services");
  } catch (const std::exception& e) {
    problems.push_back(std::string("--subnet: ") + e.what());
  }
  if (scenario.faults_size() > 0)
    problems.push_back(
        "faults: a stack has no fault schedule; use docker kill or docker service scale");
  if (!problems.empty()) throw ScenarioError(problems);
}

// Whom each task names, by host name: the network file every task reads (named_network.hpp).
dds::NamedNetwork stack_network(const ComposeOptions& o, const std::vector<Service>& services) {
  dds::NamedNetwork n;
  n.subnet = o.subnet;
  n.secure = o.secure;
  for (const auto& s : services)
    (s.args.role == dds::Role::kRobot ? n.robots : n.hubs).push_back(s.name);
  return n;
}

void write_stack_service(std::ostream& y, const Service& s, const ComposeOptions& o,
                         const fs::path& run) {
  const bool world = s.args.role == dds::Role::kWorld;
  write_service_head(y, s, o);
  y << "    configs:\n"
    << "      - {source: scenario, target: " << kStackScenario << "}\n"
    << "      - {source: network, target: " << kStackNetwork << "}\n";
  if (o.secure) {  // the swarm's files and its own: no task holds another's key
    y << "    secrets:\n";
    for (const char* f : kSharedSecrets)
      y << "      - {source: " << secret_name("", f) << ", target: " << f << "}\n";
    for (const char* f : kOwnSecrets)
      y << "      - {source: " << secret_name(s.name, f) << ", target: " << f << "}\n";
  }
  if (world)  // the result comes back through the manager's folder
    y << "    volumes:\n      - {type: bind, source: " << run.string() << ", target: /run/swarm}\n";
  y << "    networks: [swarm]\n"
    << "    init: true\n"
    << "    stop_grace_period: 5s\n"
    << "    deploy:\n"
    << "      endpoint_mode: dnsrr\n"  // the service's name is its task's address, no VIP
    << "      restart_policy: {condition: none}\n";
  std::vector<std::string> constraints;
  if (world) constraints.push_back("node.role == manager");
  if (s.args.role != dds::Role::kRobot && !o.hub_constraint.empty())
    constraints.push_back(o.hub_constraint);
  if (constraints.empty()) return;
  y << "      placement:\n        constraints:\n";
  for (const auto& c : constraints) y << "          - \"" << c << "\"\n";
}

std::string stack_yaml(const Scenario& scenario, const ComposeOptions& o,
                       const std::vector<Service>& services, const fs::path& run) {
  std::ostringstream y;
  y << "# Written by `swarm compose --stack` for scenario '" << scenario.name() << "' ("
    << services.size() << " services, vendor " << vendor_mix_name(o.vendor) << ", "
    << dds::mode_name(o.mode) << ").\n"
    << "# On a Docker Swarm manager, with the image on every node: docker stack deploy -c "
       "stack.yml NAME\n"
    << "# The world, on the manager, writes " << run.string()
    << "/result.json and events.log; docker/compose.md explains the rest.\n"
    << "version: \"3.8\"\n"
    << "networks:\n  swarm:\n    driver: overlay\n    attachable: true\n"
    << "    ipam:\n      config:\n        - subnet: " << o.subnet << "\n"
    << "configs:\n"
    << "  scenario: {file: " << (run / "scenario.yaml").string() << "}\n"
    << "  network: {file: " << (run / "network.json").string() << "}\n";
  if (o.secure) {
    const fs::path security = run.parent_path() / "security";
    y << "secrets:\n";
    for (const char* f : kSharedSecrets)
      y << "  " << secret_name("", f) << ": {file: " << (security / f).string() << "}\n";
    for (const auto& s : services)
      for (const char* f : kOwnSecrets)
        y << "  " << secret_name(s.name, f) << ": {file: " << (security / s.name / f).string()
          << "}\n";
  }
  y << "services:\n";
  for (const auto& s : services) write_stack_service(y, s, o, run);
  return y.str();
}

// `swarm compose --stack`: DIR/stack.yml and DIR/run/ (scenario.yaml, network.json).
std::string write_stack(const Scenario& scenario, const ComposeOptions& o, const std::string& dir,
                        const Layout& layout) {
  const auto services = plan_services(o, layout, "");
  check_stack(scenario, o, services.size());
  const fs::path run = fs::absolute(fs::path(dir) / "run");
  fs::create_directories(run);
  std::ofstream(run / "scenario.yaml") << to_yaml(with_effective_parameters(scenario));
  std::ofstream(run / "network.json") << dds::to_json_text(stack_network(o, services)) << "\n";
  if (o.secure) write_security(scenario, o, services, dir);
  const fs::path file = fs::path(dir) / "stack.yml";
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << stack_yaml(scenario, o, services, run);
  return file.string();
}

}  // namespace

std::string write_compose(const Scenario& scenario, const ComposeOptions& o,
                          const std::string& dir) {
  check(scenario);
  const Layout layout = make_layout(scenario);
  if (o.stack) return write_stack(scenario, o, dir, layout);
  const auto services = plan_services(o, layout, subnet_prefix(scenario, o, layout));
  const fs::path run = fs::path(dir) / "run";
  fs::create_directories(run);
  std::ofstream(run / "scenario.yaml") << to_yaml(with_effective_parameters(scenario));
  write_dds_configs(run, services, o.secure);
  if (o.secure) write_security(scenario, o, services, dir);
  const fs::path file = fs::path(dir) / "docker-compose.yml";
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << compose_yaml(scenario, o, services);
  return file.string();
}

}  // namespace swarm::orchestrator
