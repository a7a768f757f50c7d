// swarm-agent: one searching robot as its own process over DDS.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include "agent/logic.hpp"
#include "core/layout.hpp"
#include "transport/dds/named_network.hpp"
#include "transport/dds/node.hpp"
#include "transport/dds/process_args.hpp"
#include "transport/dds/process_log.hpp"

using namespace swarm;
namespace dds = swarm::transport::dds;

int main(int argc, char** argv) {
  CLI::App app{"swarm-agent: one searching robot (CPFA / MPFA or DDSA controller) over DDS"};
  auto args = dds::ProcessArgs::of(dds::Role::kRobot);
  args.add_to(app);
  CLI11_PARSE(app, argc, argv);
  const std::string name = body_name(robot_key(args.index));
  try {
    dds::start_log(name, args);
    const dds::NamedNetworkFiles network(args, name);  // --dds-network: Docker Swarm
    const Scenario s = load_scenario_file(args.scenario);
    check(s);
    const Layout layout = make_layout(s);
    if (args.index >= layout.robots.size()) {
      spdlog::error("--index {} but the scenario has {} robots", args.index, layout.robots.size());
      return 2;
    }
    dds::install_stop_handler();
    std::vector<BodyKey> depots;
    for (std::uint32_t j = 0; j < layout.depots.size(); ++j) depots.push_back(depot_key(j));
    dds::DdsBodyLink link(robot_key(args.index), dds::link_config(s, args), depots, depots);
    agent::RobotLogic robot(s, args.index, agent::site_info(layout, args.index));
    return static_cast<int>(dds::run_body_process(link, robot, args));
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
