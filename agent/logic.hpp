// Which searching-robot logic an algorithm runs: the CPFA / MPFA controller or the DDSA.
#pragma once

#include <cstdint>
#include <optional>
#include <variant>

#include "agent/cpfa_controller.hpp"
#include "agent/ddsa_controller.hpp"
#include "core/scenario.hpp"

namespace swarm::agent {

// What a robot knows a priori about its place in the layout.
struct RobotSiteInfo {
  std::uint32_t home_depot = 0;
  Vec2 nest_centre{0, 0};      // the DDSA's spirals are centred here
  std::optional<Rect> region;  // ch. 6: the robot forages only here, delivers only home
  std::uint32_t depots = 0;    // how many depots the layout has (their indices: 0..depots-1)
};

template <class Layout>
RobotSiteInfo site_info(const Layout& l, std::uint32_t i) {
  RobotSiteInfo info;
  info.home_depot = l.robots[i].home_depot;
  info.nest_centre = l.depots[info.home_depot].position;
  if (l.robots[i].region_bound) info.region = l.robots[i].region;
  info.depots = static_cast<std::uint32_t>(l.depots.size());
  return info;
}

class RobotLogic {
 public:
  RobotLogic(const Scenario& s, std::uint32_t index, const RobotSiteInfo& site);

  Command step(const Sense& s, const Inbox& in, Outbox& out) {
    return std::visit([&](auto& r) { return r.step(s, in, out); }, logic_);
  }

 private:
  std::variant<CpfaController, DdsaController> logic_;
};

}  // namespace swarm::agent
