// A per-thread cache for syscall(SYS_gettid), interposed on libc's syscall() in every program that
// links escort_wire (option ESCORT_TID_CACHE): libfastrtps 2.9's assertions ask for the thread id
// several times per received sample, and a thread's id never changes (docs/performance.md).
// An executable's definition of syscall() comes first in the lookup scope, so libfastrtps calls it;
// a forked child keeps the forking thread's cache, so pthread_atfork clears it there.
#include <dlfcn.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdarg>

namespace {

thread_local long t_tid = 0;

using SyscallFn = long (*)(long, ...);

SyscallFn libcSyscall() {
  static const SyscallFn fn = [] {
    auto f = reinterpret_cast<SyscallFn>(dlsym(RTLD_NEXT, "syscall"));
    pthread_atfork(nullptr, nullptr, [] { t_tid = 0; });
    return f;
  }();
  return fn;
}

}  // namespace

namespace escort::wire::detail {
/// @brief Referenced by dds.cpp so that this object (and its syscall) is linked into every program.
int tidCacheAnchor() { return 1; }
}  // namespace escort::wire::detail

extern "C" long syscall(long number, ...) {
  if (number == SYS_gettid) {
    if (t_tid == 0) t_tid = libcSyscall()(SYS_gettid);
    return t_tid;
  }
  // The kernel takes at most six word-sized arguments; reading six is what glibc's own wrapper does.
  va_list ap;
  va_start(ap, number);
  long a[6];
  for (long& x : a) x = va_arg(ap, long);
  va_end(ap);
  return libcSyscall()(number, a[0], a[1], a[2], a[3], a[4], a[5]);
}
