#include "orchestrator/supervisor.hpp"

#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace swarm::orchestrator {
namespace {

using SteadyClock = std::chrono::steady_clock;

double rss_mib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kib = 0;
      in >> kib;
      return kib / 1024.0;
    }
    std::string rest;
    std::getline(in, rest);
  }
  return 0;
}

// In the child, between fork and exec: only async-signal-safe calls, then exec or _exit.
[[noreturn]] void become(const ProcessSpec& spec, char** argv, pid_t group, pid_t parent) {
  setpgid(0, group);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the launcher died before we could arm the signal
  signal(SIGINT, SIG_IGN);  // Ctrl-C is the launcher's to handle: it tears down in order
  if (!spec.output.empty() && std::freopen(spec.output.c_str(), "a", stdout) != nullptr)
    dup2(fileno(stdout), fileno(stderr));
  if (spec.fd3 >= 0) dup2(spec.fd3, 3);  // dup2 clears close-on-exec
  if (spec.ns_fd >= 0 && setns(spec.ns_fd, CLONE_NEWNET) != 0) _exit(126);
  if (spec.nice > 0) {
    [[maybe_unused]] const int now = nice(spec.nice);  // an increment: its threads inherit it
  }
  for (const auto& e : spec.env) putenv(const_cast<char*>(e.c_str()));
  execv(argv[0], argv);
  _exit(127);
}

// fork + exec into `group` (0: a new one, led by the child).
pid_t spawn(const ProcessSpec& spec, pid_t group) {
  std::vector<char*> argv;
  for (const auto& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) become(spec, argv.data(), group, parent);
  setpgid(pid, group == 0 ? pid : group);  // both sides, so there is no race
  return pid;
}

}  // namespace

ProcStat proc_stat(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return {};
  const auto close = line.rfind(')');  // the command name may hold spaces and parentheses
  if (close == std::string::npos) return {};
  std::istringstream fields(line.substr(close + 2));
  ProcStat st;
  std::string skip;
  double utime = 0, stime = 0, rss_pages = 0;
  fields >> st.state;
  for (int k = 4; k <= 13; ++k) fields >> skip;  // ppid .. cmajflt
  fields >> utime >> stime;
  for (int k = 16; k <= 18; ++k) fields >> skip;  // cutime .. priority
  fields >> st.nice;
  for (int k = 20; k <= 23; ++k) fields >> skip;  // num_threads .. vsize
  fields >> rss_pages;
  const double hz = static_cast<double>(sysconf(_SC_CLK_TCK));
  st.cpu_s = (utime + stime) / hz;
  st.rss_mib = rss_pages * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
  return st;
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("signal ") + strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

std::string this_executable() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot find this executable");
  buf[n] = '\0';
  return buf;
}

int run_to_end(const std::vector<std::string>& argv) {
  std::vector<std::string> args = argv;
  std::vector<char*> c;
  for (auto& a : args) c.push_back(a.data());
  c.push_back(nullptr);
  pid_t pid = -1;
  int status = 0;
  if (posix_spawnp(&pid, c[0], nullptr, nullptr, c.data(), environ) != 0) return -1;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return status;
}

Supervisor::~Supervisor() {
  if (!torn_down_) teardown(std::chrono::milliseconds(0));
}

const Process& Supervisor::start(ProcessSpec spec) {
  Process p;
  p.pid = spawn(spec, group_);
  if (group_ == 0) group_ = p.pid;
  p.running = true;
  spec.fd3 = -1;  // handed over once: a restart gets none
  p.spec = std::move(spec);
  processes_.push_back(std::move(p));
  return processes_.back();
}

Process* Supervisor::at(const std::string& name) {
  for (auto& p : processes_)
    if (p.spec.name == name) return &p;
  return nullptr;
}

const Process* Supervisor::find(const std::string& name) const {
  for (const auto& p : processes_)
    if (p.spec.name == name) return &p;
  return nullptr;
}

bool Supervisor::signal(const std::string& name, int sig) {
  Process* p = at(name);
  if (p == nullptr || !p->running) return false;
  kill(p->pid, sig);
  return true;
}

const Process& Supervisor::restart(const std::string& name) {
  Process* p = at(name);
  if (p == nullptr) throw std::logic_error("restart of an unknown process: " + name);
  if (p->running) {
    kill(p->pid, SIGKILL);
    waitpid(p->pid, nullptr, 0);
  }
  p->pid = spawn(p->spec, group_);
  p->running = true;
  ++p->restarts;
  return *p;
}

bool Supervisor::renice_as_ours() {
  errno = 0;
  const int ours = getpriority(PRIO_PROCESS, 0);  // -1 is a niceness too: errno tells
  if (group_ == 0 || errno != 0) return false;
  // On Linux PRIO_PGRP reaches every thread of every process in the group.
  if (setpriority(PRIO_PGRP, static_cast<id_t>(group_), ours) != 0) return false;
  for (auto& p : processes_) p.spec.nice = 0;
  return true;
}

// By pid, not by group: a process restarted after every other had ended has no group to join.
std::vector<Supervisor::Exit> Supervisor::reap() {
  std::vector<Exit> out;
  for (auto& p : processes_) {
    int status = 0;
    if (!p.running || waitpid(p.pid, &status, WNOHANG) != p.pid) continue;
    p.running = false;
    p.status = status;
    out.push_back({p.spec.name, status});
  }
  return out;
}

void Supervisor::sample_memory() {
  for (auto& p : processes_)
    if (p.running) p.max_rss_mib = std::max(p.max_rss_mib, rss_mib(p.pid));
}

void Supervisor::teardown(std::chrono::milliseconds grace) {
  torn_down_ = true;
  auto signal_all = [&](int sig) {
    if (group_ > 0) kill(-group_, sig);
    for (const auto& p : processes_)
      if (p.running) kill(p.pid, sig);
  };
  signal_all(SIGCONT);  // a stopped process cannot hear TERM
  signal_all(SIGTERM);
  const auto deadline = SteadyClock::now() + grace;
  while (any_running_but("") && SteadyClock::now() < deadline) {
    reap();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  signal_all(SIGKILL);
  for (auto& p : processes_)
    if (p.running && waitpid(p.pid, &p.status, 0) == p.pid) p.running = false;
}

bool Supervisor::orphans() const {
  return group_ > 0 && kill(-group_, 0) == 0;
}

bool Supervisor::any_running_but(const std::string& name) const {
  return std::any_of(processes_.begin(), processes_.end(),
                     [&](const Process& p) { return p.running && p.spec.name != name; });
}

}  // namespace swarm::orchestrator
