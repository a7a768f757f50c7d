// The completeness rule of distributed runs: the world's manifest for a body (who in range sent
// it how many messages one tick earlier) equals exactly what the in-process Bus delivers, at
// every tick, for every body. This is what lets a DDS body know it holds all of a tick's inputs.
#include <gtest/gtest.h>

#include <map>

#include "agent/cpfa_controller.hpp"
#include "depot/static_depot.hpp"
#include "transport/inproc_bus.hpp"
#include "world/world.hpp"

namespace swarm {
namespace {

TEST(Manifest, EqualsWhatTheBusDeliversEveryTick) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  s.mutable_stop()->set_duration_s(240);
  s.mutable_parameters()->set_rate_of_laying_pheromone(0);  // plenty of radio traffic
  s.mutable_radio()->set_communication_radius_m(3.0);       // depots hear robots not at them
  const Layout layout = make_layout(s);
  world::WorldOptions opt;
  opt.radio_manifests = true;
  world::World w(s, layout, opt);
  transport::InprocBus bus(w.bodies(), s.radio().communication_radius_m(), layout.arena);
  std::vector<agent::CpfaController> robots;
  for (std::uint32_t i = 0; i < layout.robots.size(); ++i)
    robots.emplace_back(i, foraging_params(s), agent::robot_config(s),
                        Rng(s.seed(), Stream::kRobot, i), layout.robots[i].home_depot);
  std::vector<depot::StaticDepot> depots;
  for (std::uint32_t j = 0; j < layout.depots.size(); ++j)
    depots.emplace_back(j, depot::depot_config(s, layout.depots[j].radius));
  const auto& keys = w.bodies();
  std::vector<const Command*> cmds(keys.size());
  Sense sense;
  Inbox inbox;
  Outbox out;
  std::uint64_t checked = 0, nonempty = 0;
  while (!w.finished()) {
    const std::uint32_t t = w.tick();
    for (std::size_t i = 0; i < keys.size(); ++i) {
      w.sense(i, sense);
      bus.world().publish(sense);
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
      auto& link = bus.body(keys[i]);
      const Sense* si = link.sense(t);
      ASSERT_NE(si, nullptr);
      inbox.clear();
      ASSERT_TRUE(link.inbox(*si, inbox));
      std::map<BodyKey, std::pair<int, int>> got, want;
      for (const auto& p : inbox.pheromones) ++got[p.sender].first;
      for (const auto& d : inbox.depot_status) ++got[d.depot].second;
      for (const auto& m : si->manifest) want[m.sender] = {m.counts[0], m.counts[1]};
      ASSERT_EQ(got, want) << body_name(keys[i]) << " at tick " << t;
      ++checked;
      nonempty += !want.empty();
      out.clear();
      Command c = i < robots.size() ? robots[i].step(*si, inbox, out)
                                    : depots[i - robots.size()].step(*si, inbox, out);
      c.tick = t;
      c.body = keys[i];
      link.send(*si, out, c);
    }
    bus.end_tick(t);
    for (std::size_t i = 0; i < keys.size(); ++i) cmds[i] = bus.world().command(keys[i], t);
    w.step(cmds);
  }
  EXPECT_EQ(checked, 28u * 7680u);
  EXPECT_GT(nonempty, 500u);  // the rule was exercised, not vacuous
}

}  // namespace
}  // namespace swarm
