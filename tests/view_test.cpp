// The view's data: frames built from a real run (world/frame.hpp), the server's state for a
// browser that joins late, and the server itself over HTTP (orchestrator/view_server.hpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "orchestrator/engine.hpp"
#include "orchestrator/view_server.hpp"
#include "world/frame.hpp"

// Last: with OpenSSL on, it defines names that Eigen's headers (under the engine's) also use.
#include <httplib.h>

namespace swarm {
namespace {

using nlohmann::json;

Scenario small_run() {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-small.yaml");
  s.mutable_stop()->set_duration_s(40);
  return s;
}

// Every frame line of a run, parsed, and the resources on the ground after each as frames say.
struct Replayed {
  json scene;
  std::vector<json> frames;
  std::vector<std::set<std::uint32_t>> on_ground;
};

Replayed replay(const std::string& text) {
  Replayed r;
  std::istringstream in(text);
  std::string line;
  std::set<std::uint32_t> ground;
  while (std::getline(in, line)) {
    json j = json::parse(line);
    if (j.contains("scene")) {
      r.scene = j["scene"];
      continue;
    }
    if (j["full"].get<bool>()) ground.clear();
    for (const auto& id : j["gone"]) ground.erase(id.get<std::uint32_t>());
    for (const auto& n : j["new"]) ground.insert(n[0].get<std::uint32_t>());
    r.frames.push_back(j);
    r.on_ground.push_back(ground);
  }
  return r;
}

TEST(Frames, ARunsFramesAddUpToWhatIsOnTheGround) {
  orchestrator::RunOptions o;
  o.record_frames = true;
  const auto run = orchestrator::run_in_process(small_run(), o);
  const Replayed r = replay(run.frames);
  EXPECT_EQ(r.scene["robots"], 8);
  EXPECT_EQ(r.scene["depots"].size(), 2u);
  ASSERT_EQ(r.frames.size(), 40u * 32 / 3 + 1);  // every 3 ticks at 32 Hz, tick 0 included
  EXPECT_TRUE(r.frames.front()["full"].get<bool>());
  EXPECT_FALSE(r.frames.back()["full"].get<bool>());
  EXPECT_EQ(r.frames.front()["robots"].size(), 8u);
  // The changes add up to the ground at the end, which the run reports independently.
  EXPECT_EQ(r.on_ground.back().size(), run.resources_on_ground.size());
  std::size_t deliveries = 0;
  for (const auto& f : r.frames)
    for (const auto& e : f["events"])
      deliveries += e.get<std::string>().find(" delivery ") != std::string::npos;
  EXPECT_EQ(deliveries, run.metrics.resources_collected);
  EXPECT_EQ(r.frames.back()["collected"], run.metrics.resources_collected);
}

// In process the depots' pheromone waypoints come along (they lay few: the first after 223 s).
TEST(Frames, InProcessTheDepotsPheromoneWaypointsComeAlong) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  s.mutable_stop()->set_duration_s(300);
  orchestrator::RunOptions o;
  o.record_frames = true;
  const auto run = orchestrator::run_in_process(s, o);
  const Replayed r = replay(run.frames);
  const auto waypoints = [](const json& f) {
    std::size_t n = 0;
    for (const auto& d : f["pheromones"]) n += d.size();
    return n;
  };
  ASSERT_EQ(r.frames.back()["pheromones"].size(), run.depots.size());
  std::size_t most = 0, at_end = 0;
  for (const auto& f : r.frames) most = std::max(most, waypoints(f));
  for (const auto& d : run.depots) at_end += d.waypoints.size();
  EXPECT_GT(most, 0u);
  EXPECT_LE(waypoints(r.frames.back()), most);
  EXPECT_NEAR(double(waypoints(r.frames.back())), double(at_end), 1.0);  // at most 2 ticks early
}

TEST(Frames, TheTimelineKeepsDeliveriesFaultsAndDeathsOnly) {
  EXPECT_TRUE(world::timeline_event("488 delivery robot-1 r312 depot-1"));
  EXPECT_TRUE(world::timeline_event("640 death depot-0 killed"));
  EXPECT_TRUE(world::timeline_event("640 fault kill depot-0"));
  EXPECT_FALSE(world::timeline_event("12 pickup robot-1 r312"));
  EXPECT_FALSE(world::timeline_event("0 place r1 1.0 2.0"));
}

TEST(Frames, AViewDoesNotChangeTheRun) {
  const auto plain = orchestrator::run_in_process(small_run());
  orchestrator::RunOptions o;
  int frames = 0;
  o.frame = [&frames](const world::World&, const orchestrator::RunOptions::Pheromones& p) {
    frames += p().size() == 2;  // ch5-small's two depots
  };
  o.record_frames = true;
  const auto viewed = orchestrator::run_in_process(small_run(), o);
  EXPECT_EQ(frames, 40 * 32);
  EXPECT_EQ(viewed.metrics.event_log_sha256, plain.metrics.event_log_sha256);
}

// A frame line: `fields` over an empty frame (no robots, depots, changes or events).
std::string frame_line(const json& fields) {
  json f = {{"full", false},         {"robots", json::array()}, {"depots", json::array()},
            {"gone", json::array()}, {"new", json::array()},    {"events", json::array()}};
  f.update(fields);
  return f.dump();
}

TEST(FrameState, ABrowserJoiningLateGetsTheWholeGroundAndTimeline) {
  orchestrator::FrameState st;
  st.apply(R"({"scene":{"robots":1}})");
  st.apply(frame_line({{"t", 0},
                       {"full", true},
                       {"new", json::parse("[[1,0.5,0.5],[2,1,1]]")},
                       {"events", {"0 start x"}}}));
  st.apply(frame_line({{"t", 3},
                       {"gone", {1}},
                       {"new", json::parse("[[7,2,2]]")},
                       {"events", {"3 delivery robot-0 r1 depot-0"}}}));
  st.apply(R"({"note":"4 fault kill depot-0 scheduled_s=0.1"})");
  st.apply("not json at all");
  const json whole = json::parse(st.whole_frame());
  EXPECT_TRUE(whole["full"].get<bool>());
  EXPECT_EQ(whole["t"], 3);
  std::set<std::uint32_t> ids;
  for (const auto& n : whole["new"]) ids.insert(n[0].get<std::uint32_t>());
  EXPECT_EQ(ids, (std::set<std::uint32_t>{2, 7}));
  EXPECT_EQ(whole["events"].size(), 3u);
  EXPECT_EQ(whole["events"][2], "4 fault kill depot-0 scheduled_s=0.1");
  EXPECT_EQ(json::parse(st.scene())["scene"]["robots"], 1);
  st.apply(frame_line({{"t", 2000}, {"s", 62.5}, {"collected", 9}}));
  st.apply(frame_line({{"t", 4000}, {"s", 125}, {"collected", 14}}));
  EXPECT_EQ(json::parse(st.whole_frame())["per_minute"], json::parse("[0,9,5]"));  // minutes 1-3
}

// A launch's depot waypoints come as the launcher's lines between frames: a late browser gets
// the newest with its whole frame.
TEST(FrameState, ALaunchsDepotWaypointsGoWithTheWholeFrame) {
  orchestrator::FrameState st;
  st.apply(R"({"scene":{"robots":1}})");
  st.apply(R"({"depot_pheromones":[[[1.5,2,0.5]],[]],"t":2,"s":0.1})");
  st.apply(R"({"depot_pheromones":[[[1.5,2,0.25]],[[3,3,1]]],"t":4,"s":0.1})");
  st.apply(frame_line({{"t", 5}}));
  EXPECT_EQ(json::parse(st.whole_frame())["pheromones"], json::parse("[[[1.5,2,0.25]],[[3,3,1]]]"));
}

// The world server's own timeline lines (lapses) go into the frames once each, after the World's.
TEST(Frames, TheServersTimelineLinesComeOnceEach) {
  const Scenario s = small_run();
  world::World w(s, make_layout(s));
  world::FrameBuilder frames;
  std::vector<std::string> timeline{"0 lapse robot-3"};
  const json first = json::parse(frames.frame(w, false, 0, {.timeline = &timeline}));
  EXPECT_EQ(first["events"].back(), "0 lapse robot-3");
  timeline.push_back("0 lapse_survived robot-3");
  const json second = json::parse(frames.frame(w, false, 0, {.timeline = &timeline}));
  EXPECT_EQ(second["events"], json::parse(R"(["0 lapse_survived robot-3"])"));
  EXPECT_FALSE(json::parse(frames.frame(w, false, 0)).contains("late"));
}

TEST(ViewServer, ServesThePageTheStatusAndTheFramesAsEvents) {
  orchestrator::ViewOptions o;
  o.port = 0;
  orchestrator::ViewServer view(o);
  ASSERT_GT(view.port(), 0);
  view.publish(R"({"scene":{"robots":2}})");
  view.publish(R"({"t":0,"full":true,"robots":[],"depots":[],"gone":[],"new":[],"events":[]})");
  view.set_processes(json::array({{{"name", "world"}}}));
  httplib::Client http("127.0.0.1", view.port());
  const auto page = http.Get("/");
  ASSERT_TRUE(page);
  EXPECT_NE(page->body.find("<canvas id=\"arena\""), std::string::npos);
  const auto status = http.Get("/status");
  ASSERT_TRUE(status);
  const json st = json::parse(status->body);
  EXPECT_EQ(st["mode"], "live");
  EXPECT_EQ(st["processes"][0]["name"], "world");
  EXPECT_FALSE(st["finished"].get<bool>());
  // The stream: the scene and the run so far, as soon as a browser joins.
  std::string events;
  http.Get("/frames", [&](const char* data, std::size_t n) {
    events.append(data, n);
    return events.find("\"t\":0") == std::string::npos;  // enough: stop reading
  });
  EXPECT_EQ(events.rfind("data: {\"scene\"", 0), 0u);
  EXPECT_NE(events.find("\n\ndata: {"), std::string::npos);
  view.finish({{"resources_collected", 5}});
  EXPECT_TRUE(json::parse(http.Get("/status")->body)["finished"].get<bool>());
  EXPECT_EQ(http.Get("/frames.jsonl")->status, 404);  // a live view has no file to replay
}

TEST(ViewServer, ATakenPortIsNamed) {
  orchestrator::ViewOptions o;
  o.port = 0;
  orchestrator::ViewServer first(o);
  o.port = first.port();
  try {
    orchestrator::ViewServer second(o);
    FAIL() << "bound twice";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(first.port())), std::string::npos);
  }
}

}  // namespace
}  // namespace swarm
