// transport/dds/fast_syscalls.cpp: the shortcuts answer what the kernel would, and the libraries
// of the process (Fast DDS among them) call them instead of libc's.
#include <dlfcn.h>
#include <errno.h>
#include <gtest/gtest.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <set>
#include <thread>
#include <vector>

namespace {

TEST(SyscallShortcuts, LibrariesResolveThemToTheExecutable) {
  // Global lookup, as libfastrtps.so's PLT does: the executable's definitions come first.
  EXPECT_EQ(dlsym(RTLD_DEFAULT, "syscall"), reinterpret_cast<void*>(&::syscall));
  EXPECT_EQ(dlsym(RTLD_DEFAULT, "setsockopt"), reinterpret_cast<void*>(&::setsockopt));
  EXPECT_NE(dlsym(RTLD_NEXT, "syscall"), reinterpret_cast<void*>(&::syscall));  // libc's, behind
}

TEST(SyscallShortcuts, GettidIsEachThreadsOwnId) {
  EXPECT_EQ(syscall(SYS_gettid), gettid());
  EXPECT_EQ(syscall(SYS_gettid), syscall(SYS_gettid));
  std::array<long, 4> ids{};
  std::array<bool, 4> same{};  // not vector<bool>: its bits share words, so threads would race
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] {
      ids[i] = syscall(SYS_gettid);
      same[i] = syscall(SYS_gettid) == ids[i] && ids[i] == gettid();  // gettid(): the kernel's
    });
  for (auto& t : threads) t.join();
  std::set<long> distinct(ids.begin(), ids.end());
  distinct.insert(gettid());
  EXPECT_EQ(distinct.size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(same[i]) << "thread " << i;
}

TEST(SyscallShortcuts, AForkedChildAsksTheKernelAgain) {
  const long parent = syscall(SYS_gettid);  // cached in this thread
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) _exit(syscall(SYS_gettid) == gettid() && syscall(SYS_gettid) != parent ? 0 : 1);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the child got its parent's thread id";
}

TEST(SyscallShortcuts, OtherSyscallsReachTheKernelWithTheirArgumentsAndErrors) {
  EXPECT_EQ(syscall(SYS_getpid), getpid());
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const char text[] = "pheromone";
  EXPECT_EQ(syscall(SYS_write, fds[1], text, sizeof text), static_cast<long>(sizeof text));
  char back[sizeof text] = {};
  EXPECT_EQ(read(fds[0], back, sizeof back), static_cast<ssize_t>(sizeof text));
  EXPECT_STREQ(back, text);
  close(fds[0]);
  close(fds[1]);
  errno = 0;
  EXPECT_EQ(syscall(SYS_close, -1), -1);
  EXPECT_EQ(errno, EBADF);
}

TEST(SyscallShortcuts, AnOutOfRangeSendTimeoutIsRefusedAsTheKernelRefusesIt) {
  const int s = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(s, 0);
  // What UDPTransportInterface passes when its deadline is a day away.
  const timeval day{0, 86'400'000'000L};
  errno = 0;
  EXPECT_EQ(setsockopt(s, SOL_SOCKET, SO_SNDTIMEO, &day, sizeof day), -1);
  EXPECT_EQ(errno, EDOM);
  errno = 0;  // the kernel, asked directly, gives the same answer
  EXPECT_EQ(syscall(SYS_setsockopt, s, SOL_SOCKET, SO_SNDTIMEO, &day, sizeof day), -1);
  EXPECT_EQ(errno, EDOM);
  const timeval negative{0, -1};
  EXPECT_EQ(setsockopt(s, SOL_SOCKET, SO_SNDTIMEO, &negative, sizeof negative), -1);
  EXPECT_EQ(errno, EDOM);

  // Valid timeouts, and every other option, still reach the socket.
  const timeval valid{1, 500'000};
  ASSERT_EQ(setsockopt(s, SOL_SOCKET, SO_SNDTIMEO, &valid, sizeof valid), 0);
  timeval got{};
  socklen_t len = sizeof got;
  ASSERT_EQ(getsockopt(s, SOL_SOCKET, SO_SNDTIMEO, &got, &len), 0);
  EXPECT_EQ(got.tv_sec, 1);
  EXPECT_EQ(got.tv_usec, 500'000);
  const int buffer = 1 << 16;
  ASSERT_EQ(setsockopt(s, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer), 0);
  int read_back = 0;
  len = sizeof read_back;
  ASSERT_EQ(getsockopt(s, SOL_SOCKET, SO_RCVBUF, &read_back, &len), 0);
  EXPECT_GE(read_back, buffer);  // the kernel doubles it
  close(s);
}

// In a child whose kernel refuses gettid and setsockopt (seccomp, EPERM): the shortcuts still
// answer, so they never asked the kernel; a valid send timeout still reaches it and is refused.
TEST(SyscallShortcuts, TheShortcutsNeverEnterTheKernel) {
  const char* mode = std::getenv("SWARM_SYSCALL_SHORTCUTS");
  if (mode != nullptr && std::strcmp(mode, "off") == 0) GTEST_SKIP() << "shortcuts turned off";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const long tid = syscall(SYS_gettid);  // asked once, before the filter
    sock_filter code[] = {
        BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr)),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_gettid, 1, 0),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_setsockopt, 0, 1),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | EPERM),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
    };
    sock_fprog prog{static_cast<unsigned short>(sizeof code / sizeof code[0]), code};
    const int s = socket(AF_INET, SOCK_DGRAM, 0);
    if (s < 0 || prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0 ||
        prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &prog) != 0)
      _exit(77);
    if (gettid() != -1) _exit(2);  // the filter works: the kernel now refuses
    if (syscall(SYS_gettid) != tid) _exit(3);
    const timeval day{0, 86'400'000'000L}, valid{1, 0};
    errno = 0;
    if (setsockopt(s, SOL_SOCKET, SO_SNDTIMEO, &day, sizeof day) != -1 || errno != EDOM) _exit(4);
    errno = 0;
    if (setsockopt(s, SOL_SOCKET, SO_SNDTIMEO, &valid, sizeof valid) != -1 || errno != EPERM)
      _exit(5);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 77) GTEST_SKIP() << "no seccomp here";
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "2: filter ineffective, 3: gettid reached the kernel, "
         "4: the EDOM shortcut reached it, 5: a valid timeout did not";
}

}  // namespace
