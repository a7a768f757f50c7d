// Which /dev/shm entries a swarm's own processes made: the launcher removes those and nothing
// else. Linux records no creator of a tmpfs file, so ownership is what the swarm's processes were
// seen holding (open or mapped) while they ran, and an entry another process still holds is live.
#pragma once

#include <sys/types.h>

#include <set>
#include <string>
#include <vector>

namespace swarm::orchestrator::shm {

std::set<std::string> entries();           // the names in /dev/shm now
std::set<std::string> held_by(pid_t pid);  // /dev/shm names pid has open or mapped
// Processes outside process group `group` holding `name` (the caller's own process counts).
bool held_outside(const std::string& name, pid_t group);

class Ledger {
 public:
  Ledger();                 // the entries present now are someone else's
  void observe(pid_t pid);  // a process of the swarm: what it holds now is the swarm's
  struct Cleanup {
    std::vector<std::string> removed;     // the swarm's, gone with its processes
    std::vector<std::string> left_alone;  // new since the start, but not the swarm's or held live
  };
  // After the swarm's processes (group `group`) have ended.
  Cleanup clean(pid_t group) const;

 private:
  std::set<std::string> before_, seen_;
};

}  // namespace swarm::orchestrator::shm
