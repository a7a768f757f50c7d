// The floor a lock-step swarm is measured against: one "world" and N "body" processes on
// loopback exchanging one datagram each way per tick over plain UDP sockets (a Sense-sized one
// out, a Command-sized one back), the world waiting for all N before the next tick. No DDS, no
// logic: what this machine's kernel and scheduler allow for the same fan-out / fan-in.
//   udp_floor [BODIES] [SECONDS]      prints {"bodies":N,"ticks":T,"ticks_per_s":X,...} on stdout
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

constexpr std::size_t kSenseBytes = 200, kCommandBytes = 100;

int udp_socket(sockaddr_in& bound) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  bound = {};
  bound.sin_family = AF_INET;
  bound.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof bound;
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&bound), sizeof bound) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len) != 0) {
    std::perror("udp_floor: socket");
    std::exit(1);
  }
  return fd;
}

// A body: answers every datagram from the world with one of its own, until killed.
[[noreturn]] void body(int fd, const sockaddr_in& world) {
  char in[kSenseBytes], out[kCommandBytes] = {};
  while (true) {
    if (recv(fd, in, sizeof in, 0) <= 0) continue;
    sendto(fd, out, sizeof out, 0, reinterpret_cast<const sockaddr*>(&world), sizeof world);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int bodies = argc > 1 ? std::atoi(argv[1]) : 28;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 10;
  if (bodies < 1 || seconds <= 0) {
    std::fprintf(stderr, "usage: udp_floor [BODIES >= 1] [SECONDS > 0]\n");
    return 2;
  }
  sockaddr_in world_addr;
  const int world = udp_socket(world_addr);
  timeval limit{2, 0};  // a lost datagram on loopback (a full buffer) ends the run, not hangs it
  setsockopt(world, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
  std::vector<sockaddr_in> addrs(bodies);
  std::vector<pid_t> pids;
  for (int k = 0; k < bodies; ++k) {
    const int fd = udp_socket(addrs[k]);
    const pid_t pid = fork();
    if (pid == 0) body(fd, world_addr);
    close(fd);
    pids.push_back(pid);
  }
  char out[kSenseBytes] = {}, in[kCommandBytes];
  long ticks = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (const auto& a : addrs)
      sendto(world, out, sizeof out, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    for (int got = 0; got < bodies; ++got)
      if (recv(world, in, sizeof in, 0) <= 0) {
        std::fprintf(stderr, "udp_floor: a reply was lost at tick %ld\n", ticks);
        for (pid_t p : pids) kill(p, SIGKILL);
        return 1;
      }
    ++ticks;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  for (pid_t p : pids) kill(p, SIGKILL);
  for (pid_t p : pids) waitpid(p, nullptr, 0);
  std::printf("{\"bodies\": %d, \"ticks\": %ld, \"seconds\": %.3f, \"ticks_per_s\": %.1f}\n",
              bodies, ticks, elapsed, ticks / elapsed);
  return 0;
}
