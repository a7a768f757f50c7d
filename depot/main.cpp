// swarm-depot: one depot (collection zone) as its own process over DDS.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include "core/layout.hpp"
#include "depot/logic.hpp"
#include "transport/dds/named_network.hpp"
#include "transport/dds/node.hpp"
#include "transport/dds/process_args.hpp"
#include "transport/dds/process_log.hpp"

using namespace swarm;
namespace dds = swarm::transport::dds;

int main(int argc, char** argv) {
  CLI::App app{"swarm-depot: one depot, its pheromone waypoints and its exchanges, over DDS"};
  auto args = dds::ProcessArgs::of(dds::Role::kDepot);
  args.add_to(app);
  CLI11_PARSE(app, argc, argv);
  const std::string name = body_name(depot_key(args.index));
  try {
    dds::start_log(name, args);
    const dds::NamedNetworkFiles network(args, name);  // --dds-network: Docker Swarm
    const Scenario s = load_scenario_file(args.scenario);
    check(s);
    const Layout layout = make_layout(s);
    if (args.index >= layout.depots.size()) {
      spdlog::error("--index {} but the scenario has {} depots", args.index, layout.depots.size());
      return 2;
    }
    dds::install_stop_handler();
    std::vector<BodyKey> robots;
    for (std::uint32_t i = 0; i < layout.robots.size(); ++i) robots.push_back(robot_key(i));
    dds::DdsBodyLink link(depot_key(args.index), dds::link_config(s, args), robots, {});
    depot::DepotLogic logic(s, args.index, depot::site_info(layout, args.index),
                            args.mode == dds::Mode::kRealtime);
    const double hz = s.timing().tick_rate_hz();
    auto pheromones = [&logic, hz](std::uint32_t tick) {
      std::vector<Waypoint> out;
      logic.pheromones().live(tick / hz, out);
      return out;
    };
    return static_cast<int>(dds::run_body_process(link, logic, args, pheromones));
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
