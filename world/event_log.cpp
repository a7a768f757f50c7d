// Event lines and their running fingerprint.
#include "world/event_log.hpp"

#include <cstdarg>
#include <cstdio>

namespace swarm::world {

void EventLog::add(std::uint32_t tick, const char* kind) {
  char buf[128];
  const int n = std::snprintf(buf, sizeof buf, "%u %s\n", tick, kind);
  hash_.update(std::string_view(buf, n));
  ++count_;
  if (keep_lines_) lines_.emplace_back(buf, n - 1);
}

void EventLog::add(std::uint32_t tick, const char* kind, const char* fmt, ...) {
  char buf[512];
  int n = std::snprintf(buf, sizeof buf, "%u %s", tick, kind);
  if (fmt[0] != '\0' && n < static_cast<int>(sizeof buf) - 1) {
    buf[n++] = ' ';
    va_list args;
    va_start(args, fmt);
    n += std::vsnprintf(buf + n, sizeof buf - n, fmt, args);
    va_end(args);
  }
  if (n >= static_cast<int>(sizeof buf) - 1) n = static_cast<int>(sizeof buf) - 2;
  buf[n++] = '\n';
  hash_.update(std::string_view(buf, n));
  ++count_;
  if (keep_lines_) lines_.emplace_back(buf, n - 1);
}

std::string EventLog::sha256() const {
  Sha256 copy = hash_;
  return copy.hex_digest();
}

}  // namespace swarm::world
