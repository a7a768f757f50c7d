// `swarm view`, `swarm run --view` and `swarm launch --view`: one web page that draws a run from
// the world's frames (world/frame.hpp), live or replayed. cpp-httplib serves it; the frames go
// to the browser as Server-Sent Events, a one-way stream over plain HTTP that the browser
// reconnects by itself (the page only ever listens; its controls act on what it has).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace httplib {
class Server;
}

namespace swarm::orchestrator {

// What a browser that joins late needs: the scene, and one whole frame made of the frames so far.
class FrameState {
 public:
  // A scene or frame line, or a note of the launcher's (docs/view.md); anything else is ignored.
  void apply(const std::string& line);
  const std::string& scene() const { return scene_; }
  std::string whole_frame() const;  // "" before the first frame
  std::uint32_t tick() const;

 private:
  std::string scene_;
  nlohmann::json last_;                                           // the newest frame
  std::map<std::uint32_t, std::pair<double, double>> on_ground_;  // resource id: position
  std::vector<std::string> events_;                               // the timeline so far
  std::vector<std::uint32_t> collected_by_minute_;  // collected by the end of each minute
  nlohmann::json depot_pheromones_;  // a launch's: the depots' newest waypoints (null: none)
};

struct ViewOptions {
  std::string host = "127.0.0.1";  // only this machine, unless told otherwise
  int port = 8080;                 // 0: any free port
  std::string replay;              // a frames.jsonl to replay ("": a live run)
};

class ViewServer {
 public:
  // Binds and starts serving; throws std::runtime_error naming the address when it cannot.
  explicit ViewServer(ViewOptions o);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  int port() const { return port_; }
  std::string url() const;
  // A scene or frame line of the world's: kept for browsers that join later, sent to all.
  void publish(const std::string& line);
  // The process table (one object per process), served to the page every second.
  void set_processes(nlohmann::json rows);
  // The run is over: the page says so, with the run's result.
  void finish(nlohmann::json result);
  // Blocks until the process is asked to stop (swarm view).
  void wait();

 private:
  void routes();
  // The lines a browser has not had yet, from `next` on; false once the server stops.
  bool lines_after(std::uint64_t& next, std::vector<std::string>& out);

  ViewOptions options_;
  std::unique_ptr<httplib::Server> http_;
  std::thread thread_;
  int port_ = 0;
  std::mutex mutex_;
  std::condition_variable changed_;
  FrameState state_;
  std::deque<std::string> recent_;  // the newest lines, for browsers keeping up
  std::uint64_t first_recent_ = 0;  // sequence number of recent_.front()
  nlohmann::json processes_ = nlohmann::json::array();
  nlohmann::json result_;
  bool stopping_ = false;
};

}  // namespace swarm::orchestrator
