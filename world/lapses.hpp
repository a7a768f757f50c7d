// When a lapsed liveliness lease means a dead body: the world server's rule, free of DDS.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace swarm::world {

// A lapse makes the body suspect; it is dead only once a further lease passes with no liveliness
// token from it. Under loss a live body's tokens can lapse: declared dead, it would fork a
// lock-step run from the engine's (a lock-step death is never undone), and in real time drop
// its load and refuse deliveries until it rejoined.
class LapseJudge {
 public:
  using Clock = std::chrono::steady_clock;

  explicit LapseJudge(Clock::duration lease) : lease_(lease) {}

  // Body `i` lapsed at `now`, with `tokens` tokens heard from it so far. True: it was not a
  // suspect before (a second lapse keeps the first's time).
  bool lapsed(std::size_t i, std::uint64_t tokens, Clock::time_point now) {
    return suspects_.emplace(i, Suspect{now, tokens}).second;
  }

  // Judges the suspects: `tokens(i)` is the count heard so far. Returns the bodies now dead;
  // those heard from again are cleared (and counted in survived()).
  template <class Tokens>
  std::vector<std::size_t> judge(Tokens tokens, Clock::time_point now) {
    std::vector<std::size_t> dead;
    for (auto it = suspects_.begin(); it != suspects_.end();) {
      if (tokens(it->first) > it->second.tokens) {
        ++survived_;
        cleared_.push_back(it->first);
        it = suspects_.erase(it);
      } else if (now - it->second.since > lease_) {
        dead.push_back(it->first);
        it = suspects_.erase(it);
      } else {
        ++it;
      }
    }
    return dead;
  }

  // Body `i` is dead for another reason (it sent no command): no longer a suspect.
  void forget(std::size_t i) { suspects_.erase(i); }

  std::uint64_t survived() const { return survived_; }
  // The bodies judge() cleared since the last call, in the order it cleared them.
  std::vector<std::size_t> take_cleared() { return std::exchange(cleared_, {}); }
  bool any_suspect() const { return !suspects_.empty(); }

 private:
  struct Suspect {
    Clock::time_point since;
    std::uint64_t tokens;
  };
  Clock::duration lease_;
  std::map<std::size_t, Suspect> suspects_;  // by body index: judged in a fixed order
  std::uint64_t survived_ = 0;
  std::vector<std::size_t> cleared_;
};

}  // namespace swarm::world
