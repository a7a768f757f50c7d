#include "transport/dds/process_log.hpp"

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/rotating_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <limits>
#include <memory>

namespace swarm::transport::dds {
namespace {

constexpr std::uint32_t kNoTick = std::numeric_limits<std::uint32_t>::max();
std::atomic<std::uint32_t> g_tick{kNoTick};

// %k in the pattern: "tick T", or "tick -" before the run.
class TickFlag : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg&, const std::tm&,
              spdlog::memory_buf_t& dest) override {
    const std::uint32_t t = g_tick.load(std::memory_order_relaxed);
    const std::string text = t == kNoTick ? "tick -" : "tick " + std::to_string(t);
    dest.append(text.data(), text.data() + text.size());
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<TickFlag>();
  }
};

spdlog::level::level_enum spdlog_level(LogLevel l) {
  switch (l) {
    case LogLevel::kTrace:
      return spdlog::level::trace;
    case LogLevel::kDebug:
      return spdlog::level::debug;
    case LogLevel::kInfo:
      return spdlog::level::info;
    case LogLevel::kWarn:
      return spdlog::level::warn;
    case LogLevel::kError:
      return spdlog::level::err;
    case LogLevel::kOff:
      return spdlog::level::off;
  }
  return spdlog::level::info;
}

}  // namespace

void start_log(const std::string& process, LogLevel level, const std::string& file) {
  const auto lvl = spdlog_level(level);
  auto to_stderr = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  std::vector<spdlog::sink_ptr> sinks{to_stderr};
  if (file.empty()) {
    to_stderr->set_level(lvl);
  } else {
    to_stderr->set_level(std::max(lvl, spdlog::level::warn));
    auto to_file = std::make_shared<spdlog::sinks::rotating_file_sink_mt>(file, 8u << 20, 3);
    to_file->set_level(lvl);
    sinks.push_back(to_file);
  }
  auto logger = std::make_shared<spdlog::logger>(process, sinks.begin(), sinks.end());
  logger->set_level(lvl);
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  formatter->add_flag<TickFlag>('k').set_pattern("%Y-%m-%d %H:%M:%S.%e %n %k %l: %v");
  logger->set_formatter(std::move(formatter));
  logger->flush_on(spdlog::level::info);  // a process killed mid-run leaves its lines behind
  spdlog::set_default_logger(std::move(logger));
}

void set_log_tick(std::uint32_t tick) {
  g_tick.store(tick, std::memory_order_relaxed);
}

}  // namespace swarm::transport::dds
