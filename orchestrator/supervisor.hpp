// The processes of a launch: the only code that forks, signals and reaps them. One process
// group, each child dying with the launcher, memory sampled, and a teardown that leaves nothing.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace swarm::orchestrator {

struct ProcessSpec {
  std::string name;               // world, robot-3, depot-1, rogue
  std::vector<std::string> argv;  // the executable first
  std::vector<std::string> env;   // NAME=VALUE set in the child (its DDS configuration)
  std::string output;             // its stdout and stderr, appended ("": the launcher's)
  int ns_fd = -1;                 // >= 0: it joins this network namespace
  int fd3 = -1;  // >= 0: its descriptor 3 (the world's clock pipe), first start only
  int nice = 0;  // > 0: it runs this much nicer than the launcher (needs no privilege)
};

// A running process as /proc/PID/stat has it (state '-': gone).
struct ProcStat {
  char state = '-';  // R running, S sleeping, T stopped, ...
  double cpu_s = 0;  // user + system
  double rss_mib = 0;
  int nice = 0;  // its main thread's niceness
};
ProcStat proc_stat(pid_t pid);

struct Process {
  ProcessSpec spec;
  pid_t pid = -1;
  bool running = false;
  int status = 0;  // from waitpid, once it ended
  double max_rss_mib = 0;
  int restarts = 0;
};

class Supervisor {
 public:
  Supervisor() = default;
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;
  ~Supervisor();  // tears down whatever still runs

  // Starts a process in the launch's group (the first one leads it).
  const Process& start(ProcessSpec spec);
  // Sends `sig` to the process if it runs; false if it does not.
  bool signal(const std::string& name, int sig);
  // Kills the process if it runs, reaps it, and starts it again from its spec.
  const Process& restart(const std::string& name);
  struct Exit {
    std::string name;
    int status;
  };
  // The processes that ended since the last call, in the order they were reaped.
  std::vector<Exit> reap();
  // Every process of the group, and every later restart, at the launcher's niceness again; false
  // where lowering it is not permitted (root, CAP_SYS_NICE): then each stays as it was.
  bool renice_as_ours();
  // Each running process's resident set, its maximum kept.
  void sample_memory();
  // CONT then TERM to the group (each process deletes its participant), `grace` for them to
  // leave, then KILL; returns once every process is reaped.
  void teardown(std::chrono::milliseconds grace);
  // After teardown: whether any process of the group survived it.
  bool orphans() const;

  pid_t group() const { return group_; }
  const Process* find(const std::string& name) const;
  const std::vector<Process>& processes() const { return processes_; }
  bool any_running_but(const std::string& name) const;

 private:
  Process* at(const std::string& name);

  std::vector<Process> processes_;
  pid_t group_ = 0;
  bool torn_down_ = false;
};

// How a process ended, for people: "exit 2", "signal Killed".
std::string describe_status(int status);
// This program's executable (/proc/self/exe): the launcher starts its processes from its folder.
std::string this_executable();
// Runs a helper program (argv[0] looked up on PATH) to its end, its output on ours; its waitpid
// status, or -1 when it cannot start.
int run_to_end(const std::vector<std::string>& argv);

}  // namespace swarm::orchestrator
