// The run's history: one line per event, fingerprinted with SHA-256 as it is written.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/sha256.hpp"

namespace swarm::world {

class EventLog {
 public:
  explicit EventLog(bool keep_lines) : keep_lines_(keep_lines) {}
  // printf-style; each line is "<tick> <kind> <fields...>".
  void add(std::uint32_t tick, const char* kind, const char* fmt, ...)
      __attribute__((format(printf, 4, 5)));
  void add(std::uint32_t tick, const char* kind);
  std::uint64_t count() const { return count_; }
  const std::vector<std::string>& lines() const { return lines_; }
  // Fingerprint of every line so far (the log stays open).
  std::string sha256() const;

 private:
  bool keep_lines_;
  std::uint64_t count_ = 0;
  Sha256 hash_;
  std::vector<std::string> lines_;
};

}  // namespace swarm::world
