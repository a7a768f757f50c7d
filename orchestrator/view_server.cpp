#include "orchestrator/view_server.hpp"

#include <httplib.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace swarm::orchestrator {

extern const char* const kViewPage;  // view_page.html, embedded at build time

namespace {

constexpr std::size_t kRecentLines = 256;      // a browser further behind gets a whole frame
constexpr std::size_t kTimelineEvents = 5000;  // the timeline a late browser is given

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("swarm view: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string event(const std::string& line) {
  std::string l = line;
  while (!l.empty() && l.back() == '\n') l.pop_back();
  return "data: " + l + "\n\n";
}

}  // namespace

void FrameState::apply(const std::string& line) {
  nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return;
  if (j.contains("scene")) {
    scene_ = line;
    return;
  }
  if (j.contains("note")) {  // the launcher's: a fault it applied
    if (events_.size() < kTimelineEvents) events_.push_back(j["note"].get<std::string>());
    return;
  }
  if (j.contains("depot_pheromones")) {  // the launcher's: what the depots hold now
    depot_pheromones_ = std::move(j["depot_pheromones"]);
    return;
  }
  if (!j.contains("t")) return;
  if (j.value("full", false)) on_ground_.clear();
  for (const auto& id : j["gone"]) on_ground_.erase(id.get<std::uint32_t>());
  for (const auto& r : j["new"]) on_ground_[r[0]] = {r[1].get<double>(), r[2].get<double>()};
  for (const auto& e : j["events"])
    if (events_.size() < kTimelineEvents) events_.push_back(e.get<std::string>());
  const auto minute = static_cast<std::size_t>(j.value("s", 0.0) / 60);
  const std::uint32_t collected = j.value("collected", 0u);
  if (collected_by_minute_.size() <= minute)
    collected_by_minute_.resize(minute + 1,
                                collected_by_minute_.empty() ? 0 : collected_by_minute_.back());
  collected_by_minute_[minute] = collected;
  last_ = std::move(j);
}

std::string FrameState::whole_frame() const {
  if (last_.is_null()) return "";
  nlohmann::json j = last_;
  j["full"] = true;
  j["gone"] = nlohmann::json::array();
  j["new"] = nlohmann::json::array();
  for (const auto& [id, p] : on_ground_) j["new"].push_back({id, p.first, p.second});
  j["events"] = events_;
  if (!depot_pheromones_.is_null() && !j.contains("pheromones"))
    j["pheromones"] = depot_pheromones_;
  // Collected in each minute so far: the page's plot, for a browser that missed the frames.
  nlohmann::json per_minute = nlohmann::json::array();
  for (std::size_t m = 0; m < collected_by_minute_.size(); ++m)
    per_minute.push_back(collected_by_minute_[m] - (m ? collected_by_minute_[m - 1] : 0));
  j["per_minute"] = per_minute;
  return j.dump();
}

std::uint32_t FrameState::tick() const {
  return last_.is_null() ? 0 : last_.value("t", 0u);
}

ViewServer::ViewServer(ViewOptions o) : options_(std::move(o)), http_(new httplib::Server) {
  // SO_REUSEADDR only: cpp-httplib's default adds SO_REUSEPORT, with which a second view on the
  // same port binds too and the two share its browsers.
  http_->set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  routes();
  port_ = options_.port == 0
              ? http_->bind_to_any_port(options_.host)
              : (http_->bind_to_port(options_.host, options_.port) ? options_.port : -1);
  if (port_ <= 0)
    throw std::runtime_error("--view: cannot listen on " + options_.host + ":" +
                             std::to_string(options_.port) + " (taken? choose another port)");
  thread_ = std::thread([this] { http_->listen_after_bind(); });
  // Until it runs, stop() would not reach it, and the destructor would wait for ever.
  while (!http_->is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

ViewServer::~ViewServer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  http_->stop();
  if (thread_.joinable()) thread_.join();
}

std::string ViewServer::url() const {
  return "http://" + options_.host + ":" + std::to_string(port_) + "/";
}

void ViewServer::publish(const std::string& line) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_.apply(line);
    recent_.push_back(line);
    if (recent_.size() > kRecentLines) {
      recent_.pop_front();
      ++first_recent_;
    }
  }
  changed_.notify_all();
}

void ViewServer::set_processes(nlohmann::json rows) {
  std::lock_guard<std::mutex> lock(mutex_);
  processes_ = std::move(rows);
}

void ViewServer::finish(nlohmann::json result) {
  std::lock_guard<std::mutex> lock(mutex_);
  result_ = std::move(result);
}

void ViewServer::wait() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  int sig = 0;
  sigwait(&set, &sig);
}

bool ViewServer::lines_after(std::uint64_t& next, std::vector<std::string>& out) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto end = [this] { return first_recent_ + recent_.size(); };
  changed_.wait_for(lock, std::chrono::seconds(1), [&] { return stopping_ || next < end(); });
  if (stopping_) return false;
  if (next < first_recent_) {  // too far behind: one whole frame instead of what it missed
    out.push_back(state_.whole_frame());
    next = end();
  }
  for (; next < end(); ++next) out.push_back(recent_[next - first_recent_]);
  return true;
}

void ViewServer::routes() {
  http_->Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(kViewPage, "text/html; charset=utf-8");
  });
  http_->Get("/status", [this](const httplib::Request&, httplib::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    const nlohmann::json j = {{"mode", options_.replay.empty() ? "live" : "replay"},
                              {"processes", processes_},
                              {"finished", !result_.is_null()},
                              {"result", result_}};
    res.set_content(j.dump(), "application/json");
  });
  http_->Get("/frames.jsonl", [this](const httplib::Request&, httplib::Response& res) {
    if (options_.replay.empty()) {
      res.status = 404;
      return;
    }
    res.set_content(read_file(options_.replay), "application/x-ndjson");
  });
  http_->Get("/frames", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream", [this, next = std::uint64_t{0}, joined = false](
                                 std::size_t, httplib::DataSink& sink) mutable {
          std::vector<std::string> out;
          if (!joined) {  // a browser joining: the scene and the run so far, as one frame
            joined = true;
            std::lock_guard<std::mutex> lock(mutex_);
            if (!state_.scene().empty()) out.push_back(state_.scene());
            if (auto whole = state_.whole_frame(); !whole.empty()) out.push_back(whole);
            next = first_recent_ + recent_.size();
          } else if (!lines_after(next, out)) {
            return false;
          }
          std::string chunk = out.empty() ? std::string(": still here\n\n") : std::string();
          for (const auto& l : out) chunk += event(l);
          return sink.write(chunk.data(), chunk.size());
        });
  });
}

}  // namespace swarm::orchestrator
