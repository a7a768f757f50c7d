// The algorithm -> robot logic table.
#include "agent/logic.hpp"

namespace swarm::agent {
namespace {

std::variant<CpfaController, DdsaController> make(const Scenario& s, std::uint32_t index,
                                                  const RobotSiteInfo& site) {
  RobotConfig config = robot_config(s);
  if (site.region) {
    config.forage_area = site.region->inset(s.arena().forage_inset_m());
    config.home_only = true;
  }
  config.depots = site.depots;
  Rng rng(s.seed(), Stream::kRobot, index);
  if (s.algorithm() == scenario::DDSA)
    return DdsaController(index, s.robots().count(), config, s.ddsa().gap_m(), site.nest_centre,
                          rng, site.home_depot);
  return CpfaController(index, foraging_params(s), config, rng, site.home_depot);
}

}  // namespace

RobotLogic::RobotLogic(const Scenario& s, std::uint32_t index, const RobotSiteInfo& site)
    : logic_(make(s, index, site)) {}

}  // namespace swarm::agent
