// swarm-agent: one searching robot as its own process over DDS.
#include <CLI/CLI.hpp>

#include <iostream>

#include "agent/logic.hpp"
#include "transport/dds/flags.hpp"
#include "transport/dds/node.hpp"
#include "core/layout.hpp"

using namespace swarm;
namespace dds = swarm::transport::dds;

int main(int argc, char** argv) {
  CLI::App app{"swarm-agent: one searching robot (CPFA / MPFA or DDSA controller) over DDS"};
  std::string scenario_path, vendor_name = "cyclone", mode_name = "lockstep";
  std::uint32_t index = 0;
  int domain = 0, ready_timeout = 60;
  app.add_option("--scenario", scenario_path, "scenario file as run (written by swarm launch)")->required();
  app.add_option("--index", index, "robot index (robot-N)")->required();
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
    std::cerr << "swarm-agent: --vendor is fast or cyclone, --mode lockstep or realtime\n";
    return 2;
  }
  try {
    const Scenario s = load_scenario_file(scenario_path);
    check(s);
    const Layout layout = make_layout(s);
    if (index >= layout.robots.size()) {
      std::cerr << "swarm-agent: --index " << index << " but the scenario has " << layout.robots.size() << " robots\n";
      return 2;
    }
    dds::install_stop_handler();
    std::vector<BodyKey> depots;
    for (std::uint32_t j = 0; j < layout.depots.size(); ++j) depots.push_back(depot_key(j));
    dds::DdsBodyLink link(robot_key(index), dds::link_config(s, vendor, domain, mode, std::chrono::milliseconds(repair_ms)), depots, depots);
    agent::RobotLogic robot(s, index, agent::site_info(layout, index));
    return static_cast<int>(dds::run_body(link, robot, mode, std::chrono::seconds(ready_timeout)));
  } catch (const std::exception& e) {
    std::cerr << "swarm-agent robot-" << index << ": " << e.what() << "\n";
    return 1;
  }
}
