// Two system calls that Debian's Fast DDS 2.9 makes for every sample and that cannot change
// anything, answered here without entering the kernel. Linked into every executable that links
// swarm_dds, so these definitions interpose on libc's for the whole process (libfastrtps.so
// calls them through its PLT).
//
// 1. syscall(SYS_gettid). Debian builds libfastrtps without NDEBUG, and WriterProxy asserts
//    `get_mutex_owner() == get_thread_id()` (a raw gettid) about seven times per sample a
//    reliable reader receives. A thread's id never changes, so each thread asks the kernel once.
// 2. setsockopt(SOL_SOCKET, SO_SNDTIMEO, tv) with tv_usec outside [0, 1e6). UDPTransportInterface
//    sets the send timeout before every datagram from the time left to its deadline, which is
//    usually a day away: tv_usec then holds the whole duration, and the kernel returns EDOM. We
//    return EDOM exactly as the kernel would; valid timeouts still reach it.
//
// On this VM a system call costs about 1 us; these two were about a quarter of the CPU per tick
// of a lock-step Fast DDS swarm, 610 of its 780 system calls (docs/distributed.md).
// SWARM_SYSCALL_SHORTCUTS=off turns both off, for comparisons.
#include <dlfcn.h>
#include <errno.h>
#include <pthread.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <cstdarg>
#include <cstdlib>
#include <cstring>

namespace {

using SyscallFn = long (*)(long, ...);
using SetsockoptFn = int (*)(int, int, int, const void*, socklen_t);

// Resolved without a function-local static: libstdc++'s guard for one waits with
// syscall(SYS_futex), which would come back here.
std::atomic<SyscallFn> real_syscall{nullptr};
std::atomic<SetsockoptFn> real_setsockopt{nullptr};

// The definition behind ours (libc's, or a sanitizer's interceptor), looked up once.
template <class Fn>
Fn next(std::atomic<Fn>& slot, const char* name) {
  Fn f = slot.load(std::memory_order_relaxed);
  if (f == nullptr) {
    f = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, name));
    slot.store(f, std::memory_order_relaxed);
  }
  return f;
}
SyscallFn next_syscall() {
  return next(real_syscall, "syscall");
}
SetsockoptFn next_setsockopt() {
  return next(real_setsockopt, "setsockopt");
}

// Off (zero-initialized) until static initialization reads the environment: before that, every
// call goes to libc unchanged.
std::atomic<bool> shortcuts{false};
bool shortcuts_on() {
  return shortcuts.load(std::memory_order_relaxed);
}

thread_local pid_t cached_tid = 0;  // 0: not asked yet (no thread has id 0)

[[maybe_unused]] const int kInit = [] {
  next_syscall();
  next_setsockopt();
  // fork() copies the forking thread's cache into a child whose thread has another id.
  const int rc = pthread_atfork(nullptr, nullptr, [] { cached_tid = 0; });
  const char* v = std::getenv("SWARM_SYSCALL_SHORTCUTS");
  shortcuts.store(v == nullptr || std::strcmp(v, "off") != 0);
  return rc;
}();

}  // namespace

extern "C" long syscall(long number, ...) {
  if (number == SYS_gettid && shortcuts_on()) {
    if (cached_tid == 0) cached_tid = gettid();
    return cached_tid;
  }
  // The kernel takes at most six arguments in registers; read six, as libc's own wrapper does.
  va_list ap;
  va_start(ap, number);
  long a[6];
  for (long& x : a) x = va_arg(ap, long);
  va_end(ap);
  return next_syscall()(number, a[0], a[1], a[2], a[3], a[4], a[5]);
}

extern "C" int setsockopt(int fd, int level, int name, const void* value, socklen_t length) {
  // On a socket (the only fd Fast DDS passes), the kernel answers EDOM; on a bad fd it would say
  // EBADF, which no caller here distinguishes.
  if (level == SOL_SOCKET && name == SO_SNDTIMEO && length >= sizeof(timeval) && value != nullptr &&
      shortcuts_on()) {
    timeval tv;
    std::memcpy(&tv, value, sizeof tv);
    if (tv.tv_usec < 0 ||
        tv.tv_usec >= 1000000) {  // the kernel's own check (sock_copy_user_timeval)
      errno = EDOM;
      return -1;
    }
  }
  return next_setsockopt()(fd, level, name, value, length);
}
