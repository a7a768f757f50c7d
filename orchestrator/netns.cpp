#include "orchestrator/netns.hpp"

#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <queue>
#include <stdexcept>

extern char** environ;

namespace swarm::orchestrator {
namespace fs = std::filesystem;
namespace {

constexpr const char* kTun = "swarm0";
constexpr const char* kPrefix = "swarm-";

// Runs a command (iproute2), waits for it; throws naming it when it fails.
void run(const std::vector<std::string>& argv, bool must = true) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  if (!must) posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  const int err = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  int status = 0;
  if (err == 0) waitpid(pid, &status, 0);
  if (must && (err != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)) {
    std::string cmd;
    for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
    throw std::runtime_error("--netns: '" + cmd + "' failed" +
                             (err ? std::string(": ") + std::strerror(err) : ""));
  }
}

// Namespaces left by a launcher that was killed: swarm-PID-hN whose PID is gone.
void remove_stale() {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/run/netns", ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(kPrefix, 0) != 0) continue;
    const auto dash = n.find('-', std::strlen(kPrefix));
    if (dash == std::string::npos) continue;
    const pid_t owner = static_cast<pid_t>(std::atoi(n.substr(std::strlen(kPrefix), dash).c_str()));
    if (owner > 0 && kill(owner, 0) != 0 && errno == ESRCH) run({"ip", "netns", "del", n}, false);
  }
}

using Clock = std::chrono::steady_clock;

struct Packet {
  Clock::time_point release;
  std::uint64_t seq;
  int to;
  std::vector<std::uint8_t> bytes;
  bool operator>(const Packet& o) const {
    return release > o.release || (release == o.release && seq > o.seq);
  }
};

}  // namespace

struct Netns::Host {
  std::string name;
  int ns_fd = -1, tun_fd = -1;
  Netem netem;
  bool cut = false;
  std::uint64_t sent = 0, delivered = 0, lost = 0, partitioned = 0, duplicated = 0, foreign = 0;
};

Netns::Netns(int hosts, const std::string& tag, std::uint64_t seed)
    : rng_(seed * 0x9E3779B97F4A7C15ull + 1) {
  if (geteuid() != 0)
    throw std::runtime_error("--netns needs root (network namespaces and TUN devices)");
  if (access("/dev/net/tun", R_OK | W_OK) != 0)
    throw std::runtime_error("--netns needs /dev/net/tun");
  if (hosts < 2 || hosts > 200) throw std::runtime_error("--netns-hosts: between 2 and 200");
  remove_stale();
  const int self = open("/proc/self/ns/net", O_RDONLY | O_CLOEXEC);
  if (self < 0) throw std::runtime_error("--netns: cannot open this process's network namespace");
  try {
    for (int i = 0; i < hosts; ++i) {
      auto h = std::make_unique<Host>();
      h->name = std::string(kPrefix) + tag + "-h" + std::to_string(i);
      run({"ip", "netns", "add", h->name});
      hosts_.push_back(std::move(h));
      Host& host = *hosts_.back();
      host.ns_fd = open(("/run/netns/" + host.name).c_str(), O_RDONLY | O_CLOEXEC);
      if (host.ns_fd < 0 || setns(host.ns_fd, CLONE_NEWNET) != 0)
        throw std::runtime_error("--netns: cannot enter " + host.name + ": " +
                                 std::strerror(errno));
      // The TUN device is made inside the host's namespace; its fd stays ours.
      host.tun_fd = open("/dev/net/tun", O_RDWR | O_NONBLOCK | O_CLOEXEC);
      ifreq ifr{};
      ifr.ifr_flags = IFF_TUN | IFF_NO_PI;
      std::strncpy(ifr.ifr_name, kTun, IFNAMSIZ - 1);
      const bool ok = host.tun_fd >= 0 && ioctl(host.tun_fd, TUNSETIFF, &ifr) == 0;
      const int why = errno;
      setns(self, CLONE_NEWNET);
      if (!ok)
        throw std::runtime_error("--netns: cannot create a TUN device in " + host.name + ": " +
                                 std::strerror(why));
      run({"ip", "-n", host.name, "link", "set", "lo", "up"});
      run({"ip", "-n", host.name, "addr", "add", address(i) + "/24", "dev", kTun});
      run({"ip", "-n", host.name, "link", "set", kTun, "up"});
    }
  } catch (...) {
    close(self);
    for (auto& h : hosts_) {
      if (h->tun_fd >= 0) close(h->tun_fd);
      if (h->ns_fd >= 0) close(h->ns_fd);
      run({"ip", "netns", "del", h->name}, false);
    }
    throw;
  }
  close(self);
  router_ = std::thread([this] { route(); });
}

Netns::~Netns() {
  stop_.store(true);
  if (router_.joinable()) router_.join();
  for (auto& h : hosts_) {
    if (h->tun_fd >= 0) close(h->tun_fd);
    if (h->ns_fd >= 0) close(h->ns_fd);
    run({"ip", "netns", "del", h->name}, false);
  }
}

const std::string& Netns::name(int host) const {
  return hosts_.at(host)->name;
}
std::string Netns::address_of(int host) {
  return "10.231.0." + std::to_string(host + 1);
}
int Netns::fd(int host) const {
  return hosts_.at(host)->ns_fd;
}

void Netns::set_netem(int host, const Netem& n) {
  std::lock_guard<std::mutex> lock(mu_);
  for (int i = 0; i < hosts(); ++i)
    if (host < 0 || host == i) hosts_[i]->netem = n;
}

void Netns::set_partition(int host, bool cut) {
  std::lock_guard<std::mutex> lock(mu_);
  for (int i = 0; i < hosts(); ++i)
    if (host < 0 || host == i) hosts_[i]->cut = cut;
}

nlohmann::json Netns::stats() const {
  nlohmann::json out = nlohmann::json::array();
  auto& self = const_cast<Netns&>(*this);
  std::lock_guard<std::mutex> lock(self.mu_);
  for (const auto& h : hosts_)
    out.push_back({{"host", h->name},
                   {"sent", h->sent},
                   {"delivered", h->delivered},
                   {"lost", h->lost},
                   {"partitioned", h->partitioned},
                   {"duplicated", h->duplicated},
                   {"netem", h->netem.tc_args()},
                   {"cut", h->cut}});
  return out;
}

void Netns::route() {
  // Packets each host's kernel routes to another host come out of its TUN device; they go into
  // the destination's after what netem would do to them on the sender's egress.
  std::priority_queue<Packet, std::vector<Packet>, std::greater<Packet>> queue;
  std::uint64_t seq = 0;
  auto uniform = [this] {  // splitmix64
    std::uint64_t z = (rng_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  std::vector<pollfd> fds;
  for (const auto& h : hosts_) fds.push_back({h->tun_fd, POLLIN, 0});
  std::vector<std::uint8_t> buf(65536);
  while (!stop_.load()) {
    int timeout_ms = 20;
    if (!queue.empty()) {
      const auto wait =
          std::chrono::duration_cast<std::chrono::milliseconds>(queue.top().release - Clock::now());
      timeout_ms = static_cast<int>(std::clamp<long long>(wait.count(), 0, 20));
    }
    poll(fds.data(), fds.size(), timeout_ms);
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (!(fds[i].revents & POLLIN)) continue;
      ssize_t n;
      while ((n = read(fds[i].fd, buf.data(), buf.size())) > 0) {
        Host& from = *hosts_[i];
        // IPv4 to 10.231.0.X only; anything else (IPv6 solicitations) has nowhere to go.
        if (n < 20 || (buf[0] >> 4) != 4 || buf[16] != 10 || buf[17] != 231 || buf[18] != 0) {
          ++from.foreign;
          continue;
        }
        const int to = static_cast<int>(buf[19]) - 1;
        if (to < 0 || to >= hosts() || to == static_cast<int>(i)) {
          ++from.foreign;
          continue;
        }
        std::lock_guard<std::mutex> lock(mu_);
        ++from.sent;
        if (from.cut || hosts_[to]->cut) {
          ++from.partitioned;
          continue;
        }
        const Netem& ne = from.netem;
        if (ne.loss_pct > 0 && uniform() * 100 < ne.loss_pct) {
          ++from.lost;
          continue;
        }
        const int copies = ne.duplicate_pct > 0 && uniform() * 100 < ne.duplicate_pct ? 2 : 1;
        from.duplicated += copies - 1;
        for (int c = 0; c < copies; ++c) {
          const double ms = std::max(0.0, ne.delay_ms + ne.jitter_ms * (2 * uniform() - 1));
          queue.push({Clock::now() + std::chrono::microseconds(static_cast<long long>(ms * 1000)),
                      seq++, to, std::vector<std::uint8_t>(buf.begin(), buf.begin() + n)});
        }
      }
    }
    const auto now = Clock::now();
    while (!queue.empty() && queue.top().release <= now) {
      const Packet& p = queue.top();
      if (write(hosts_[p.to]->tun_fd, p.bytes.data(), p.bytes.size()) > 0) {
        std::lock_guard<std::mutex> lock(mu_);
        ++hosts_[p.to]->delivered;
      }
      queue.pop();
    }
  }
}

}  // namespace swarm::orchestrator
