#include "transport/dds/process_records.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace swarm::transport::dds {

nlohmann::json rejections_json(const Rejections& r) {
  return {{"forged", r.forged},
          {"invalid", r.invalid},
          {"unknown", r.unknown},
          {"out_of_time", r.out_of_time},
          {"before_rebind", r.before_rebind}};
}

namespace {

Rejections rejections_of(const nlohmann::json& j) {
  Rejections r;
  r.forged = j.at("forged").get<std::uint64_t>();
  r.invalid = j.at("invalid").get<std::uint64_t>();
  r.unknown = j.at("unknown").get<std::uint64_t>();
  r.out_of_time = j.at("out_of_time").get<std::uint64_t>();
  r.before_rebind = j.at("before_rebind").get<std::uint64_t>();
  return r;
}

}  // namespace

std::string to_line(const ClockRecord& r) {
  return nlohmann::json{{"tick", r.tick}, {"carrying", r.carrying}}.dump() + "\n";
}

std::optional<ClockRecord> clock_record(const std::string& line) {
  const auto j = nlohmann::json::parse(line, nullptr, false);
  if (!j.is_object() || !j.contains("tick") || !j["tick"].is_number_unsigned() ||
      !j.contains("carrying") || !j["carrying"].is_array())
    return std::nullopt;
  ClockRecord r;
  r.tick = j["tick"].get<std::uint32_t>();
  for (const auto& i : j["carrying"]) {
    if (!i.is_number_unsigned()) return std::nullopt;
    r.carrying.push_back(i.get<std::uint32_t>());
  }
  return r;
}

void ClockReader::read() {
  char buf[4096];
  ssize_t n;
  while (fd_ >= 0 && (n = ::read(fd_, buf, sizeof buf)) > 0)
    partial_.append(buf, static_cast<std::size_t>(n));
  std::size_t start = 0, nl;
  while ((nl = partial_.find('\n', start)) != std::string::npos) {
    std::string line = partial_.substr(start, nl - start);
    if (auto r = clock_record(line))
      latest_ = std::move(*r);
    else if (other_)
      other_(line);
    start = nl + 1;
  }
  partial_.erase(0, start);
}

RecordPipe::RecordPipe(int fd) : fd_(fd) {
  if (fd_ < 0) return;
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
  fcntl(fd_, F_SETPIPE_SZ, 1 << 20);  // a few frames of a large swarm; refused: the default
}

void RecordPipe::flush() {
  while (!pending_.empty()) {
    const ssize_t n = ::write(fd_, pending_.data(), pending_.size());
    if (n < 0) {
      closed_ = errno == EPIPE;
      return;
    }
    pending_.erase(0, static_cast<std::size_t>(n));
  }
}

bool RecordPipe::send(const std::string& line, bool droppable) {
  if (fd_ < 0 || closed_) return false;
  flush();
  // A launcher that stopped reading: records beyond a few MiB are dropped rather than kept.
  if (droppable ? !pending_.empty() : pending_.size() > (8u << 20)) return false;
  pending_ += line;
  flush();
  return !closed_;
}

void ClockReader::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

TopicCounts& TopicCounts::operator+=(const TopicCounts& o) {
  sense += o.sense;
  command += o.command;
  pheromone += o.pheromone;
  depot_status += o.depot_status;
  pose += o.pose;
  probe += o.probe;
  return *this;
}

nlohmann::json to_json(const TopicCounts& t) {
  return {{"sense", t.sense}, {"command", t.command},           {"pheromone", t.pheromone},
          {"pose", t.pose},   {"depot_status", t.depot_status}, {"probe", t.probe}};
}

namespace {

TopicCounts topic_counts(const nlohmann::json& j) {
  TopicCounts t;
  t.sense = j.at("sense").get<std::uint64_t>();
  t.command = j.at("command").get<std::uint64_t>();
  t.pheromone = j.at("pheromone").get<std::uint64_t>();
  t.depot_status = j.at("depot_status").get<std::uint64_t>();
  t.pose = j.at("pose").get<std::uint64_t>();
  t.probe = j.at("probe").get<std::uint64_t>();
  return t;
}

}  // namespace

std::string to_json(const BodyCounters& c) {
  return nlohmann::json{{"body", c.body},
                        {"rejected", rejections_json(c.rejected)},
                        {"received", to_json(c.received)},
                        {"published", to_json(c.published)},
                        {"ticks_acted", c.ticks_acted},
                        {"ticks_skipped", c.ticks_skipped},
                        {"sent", c.sent},
                        {"rounds", c.rounds},
                        {"matched_readers", c.matched_readers},
                        {"samples_read", c.samples_read},
                        {"denied_endpoints", c.denied_endpoints}}
      .dump();
}

BodyCounters body_counters(const std::string& json) {
  try {
    const auto j = nlohmann::json::parse(json);
    BodyCounters c;
    c.body = j.at("body").get<std::string>();
    c.rejected = rejections_of(j.at("rejected"));
    c.received = topic_counts(j.at("received"));
    c.published = topic_counts(j.at("published"));
    c.ticks_acted = j.at("ticks_acted").get<std::uint64_t>();
    c.ticks_skipped = j.at("ticks_skipped").get<std::uint64_t>();
    c.sent = j.at("sent").get<std::uint64_t>();
    c.rounds = j.at("rounds").get<std::uint64_t>();
    c.matched_readers = j.at("matched_readers").get<std::uint64_t>();
    c.samples_read = j.at("samples_read").get<std::uint64_t>();
    c.denied_endpoints = j.at("denied_endpoints").get<std::uint64_t>();
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("body counters: ") + e.what());
  }
}

bool write_counters(const std::string& path, const BodyCounters& c) {
  if (path.empty()) return true;
  std::ofstream out(path);
  out << to_json(c) << "\n";
  return static_cast<bool>(out);
}

std::string to_json(const LiveRecord& r) {
  nlohmann::json w = nlohmann::json::array();
  for (const Waypoint& p : r.pheromones)
    w.push_back({p.position.x(), p.position.y(), p.strength, p.density});
  return nlohmann::json{{"process", r.process},
                        {"tick", r.tick},
                        {"monotonic_ms", r.monotonic_ms},
                        {"received", to_json(r.received)},
                        {"published", to_json(r.published)},
                        {"pheromones", w}}
      .dump();
}

LiveRecord live_record(const std::string& json) {
  try {
    const auto j = nlohmann::json::parse(json);
    LiveRecord r;
    r.process = j.at("process").get<std::string>();
    r.tick = j.at("tick").get<std::uint32_t>();
    r.monotonic_ms = j.at("monotonic_ms").get<std::int64_t>();
    r.received = topic_counts(j.at("received"));
    r.published = topic_counts(j.at("published"));
    for (const auto& p : j.at("pheromones"))
      r.pheromones.push_back({{p.at(0).get<double>(), p.at(1).get<double>()},
                              p.at(2).get<double>(),
                              p.at(3).get<std::uint32_t>()});
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a live record: ") + e.what());
  }
}

std::optional<LiveRecord> read_live(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  if (!in || !std::getline(in, text)) return std::nullopt;
  try {
    return live_record(text);
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
}

std::int64_t monotonic_ms() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return std::int64_t{now.tv_sec} * 1000 + now.tv_nsec / 1000000;
}

LiveWriter::LiveWriter(std::string path, std::chrono::milliseconds period)
    : path_(std::move(path)), period_(period) {}

bool LiveWriter::due() const {
  return !path_.empty() && std::chrono::steady_clock::now() - last_ >= period_;
}

bool LiveWriter::write(LiveRecord r) {
  last_ = std::chrono::steady_clock::now();
  r.monotonic_ms = monotonic_ms();
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << to_json(r) << "\n";
    if (!out) return false;
  }
  return std::rename(tmp.c_str(), path_.c_str()) == 0;
}

}  // namespace swarm::transport::dds
