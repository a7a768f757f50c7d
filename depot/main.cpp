// swarm-depot: one depot (collection zone) as its own process over DDS.
#include <CLI/CLI.hpp>

#include <iostream>

#include "depot/logic.hpp"
#include "transport/dds/flags.hpp"
#include "transport/dds/node.hpp"
#include "core/layout.hpp"

using namespace swarm;
namespace dds = swarm::transport::dds;

int main(int argc, char** argv) {
  CLI::App app{"swarm-depot: one depot, its pheromone waypoints and its exchanges, over DDS"};
  std::string scenario_path, vendor_name = "cyclone", mode_name = "lockstep";
  std::uint32_t index = 0;
  int domain = 0, ready_timeout = 60;
  app.add_option("--scenario", scenario_path, "scenario file as run (written by swarm launch)")->required();
  app.add_option("--index", index, "depot index (depot-N)")->required();
  app.add_option("--vendor", vendor_name, "fast | cyclone");
  app.add_option("--domain", domain, "DDS domain id");
  app.add_option("--mode", mode_name, "lockstep | realtime");
  app.add_option("--ready-timeout", ready_timeout, "seconds to wait for the world");
  int repair_ms = 100;
  dds::add_repair_flag(app, repair_ms);
  CLI11_PARSE(app, argc, argv);
  dds::Vendor vendor;
  dds::Mode mode;
  if (!dds::parse_vendor(vendor_name, vendor) || !dds::parse_mode(mode_name, mode)) {
    std::cerr << "swarm-depot: --vendor is fast or cyclone, --mode lockstep or realtime\n";
    return 2;
  }
  try {
    const Scenario s = load_scenario_file(scenario_path);
    check(s);
    const Layout layout = make_layout(s);
    if (index >= layout.depots.size()) {
      std::cerr << "swarm-depot: --index " << index << " but the scenario has " << layout.depots.size() << " depots\n";
      return 2;
    }
    dds::install_stop_handler();
    std::vector<BodyKey> robots;
    for (std::uint32_t i = 0; i < layout.robots.size(); ++i) robots.push_back(robot_key(i));
    dds::DdsBodyLink link(depot_key(index), dds::link_config(s, vendor, domain, mode, std::chrono::milliseconds(repair_ms)), robots, {});
    depot::DepotLogic logic(s, index, depot::site_info(layout, index), mode == dds::Mode::kRealtime);
    return static_cast<int>(dds::run_body(link, logic, mode, std::chrono::seconds(ready_timeout)));
  } catch (const std::exception& e) {
    std::cerr << "swarm-depot depot-" << index << ": " << e.what() << "\n";
    return 1;
  }
}
