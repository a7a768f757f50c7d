// The launcher's /dev/shm ledger with real processes: it removes what the swarm's processes held,
// also after they were killed, and leaves every other new entry alone.
#include "orchestrator/shm.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace shm = swarm::orchestrator::shm;
namespace fs = std::filesystem;

namespace {

std::string name(const std::string& what) {
  return "swarm-shm-test-" + std::to_string(getpid()) + "-" + what;
}

std::string path_of(const std::string& entry) {  // as shm_open and shm_unlink take it
  std::string p = "/";
  p += entry;
  return p;
}

bool exists(const std::string& entry) {
  return fs::exists(fs::path("/dev/shm") / entry);
}

// A child in a process group of its own (as the launcher's children are) that creates `entry`
// with shm_open and keeps it open (`mapped` false) or mapped only; returns once it holds it.
pid_t holder(const std::string& entry, bool mapped) {
  int ready[2];
  if (pipe(ready) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const int fd = shm_open(path_of(entry).c_str(), O_CREAT | O_RDWR, 0600);
    if (fd < 0 || ftruncate(fd, 4096) != 0) _exit(1);
    if (mapped) {
      if (mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0) == MAP_FAILED) _exit(1);
      close(fd);
    }
    const char c = 'r';
    if (write(ready[1], &c, 1) != 1) _exit(1);
    for (;;) pause();
  }
  close(ready[1]);
  char c = 0;
  const bool ok = read(ready[0], &c, 1) == 1;
  close(ready[0]);
  return ok ? pid : -1;
}

void stop(pid_t pid) {
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

}  // namespace

TEST(Shm, HeldByReadsOpenDescriptorsAndMappings) {
  const pid_t by_fd = holder(name("fd"), false);
  const pid_t by_map = holder(name("map"), true);
  ASSERT_GT(by_fd, 0);
  ASSERT_GT(by_map, 0);
  EXPECT_EQ(shm::held_by(by_fd).count(name("fd")), 1u);
  EXPECT_EQ(shm::held_by(by_map).count(name("map")), 1u);
  EXPECT_EQ(shm::held_by(by_map).count(name("fd")), 0u);
  EXPECT_FALSE(shm::held_outside(name("map"), by_map));  // only its own group holds it
  stop(by_fd);
  stop(by_map);
  shm_unlink(path_of(name("fd")).c_str());
  shm_unlink(path_of(name("map")).c_str());
}

TEST(Shm, LedgerRemovesOnlyWhatTheSwarmHeldEvenAfterAKill) {
  std::ofstream(fs::path("/dev/shm") / name("before")) << "x";  // there before the launch
  shm::Ledger ledger;
  const pid_t swarm = holder(name("own"), true);
  ASSERT_GT(swarm, 0);
  const pid_t other = holder(name("other"), true);  // another program's, live
  ASSERT_GT(other, 0);
  std::ofstream(fs::path("/dev/shm") / name("foreign"))
      << "x";  // made during the run, held by none
  ledger.observe(swarm);
  stop(swarm);  // killed: it cannot remove its own

  const auto c = ledger.clean(swarm);  // its pid is its group's id
  EXPECT_EQ(std::count(c.removed.begin(), c.removed.end(), name("own")), 1);
  EXPECT_FALSE(exists(name("own")));
  for (const char* kept : {"other", "foreign"}) {
    EXPECT_EQ(std::count(c.left_alone.begin(), c.left_alone.end(), name(kept)), 1) << kept;
    EXPECT_TRUE(exists(name(kept))) << kept;
  }
  EXPECT_TRUE(exists(name("before")));
  EXPECT_EQ(std::count(c.left_alone.begin(), c.left_alone.end(), name("before")), 0);
  stop(other);
  for (const char* f : {"before", "other", "foreign"}) fs::remove(fs::path("/dev/shm") / name(f));
}

TEST(Shm, AnEntryTheSwarmSharesWithALiveProcessStays) {
  shm::Ledger ledger;
  const pid_t swarm = holder(name("shared"), true);
  ASSERT_GT(swarm, 0);
  ledger.observe(swarm);
  const int fd = shm_open(path_of(name("shared")).c_str(), O_RDWR, 0600);  // this process: outside
  ASSERT_GE(fd, 0);
  stop(swarm);
  const auto c = ledger.clean(swarm);
  EXPECT_TRUE(c.removed.empty());
  EXPECT_TRUE(exists(name("shared")));
  close(fd);
  shm_unlink(path_of(name("shared")).c_str());
}
