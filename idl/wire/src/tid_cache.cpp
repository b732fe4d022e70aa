// A per-thread cache for syscall(SYS_gettid), interposed on libc's syscall() for the processes that
// link escort_dds.
//
// Why: Debian builds libfastrtps 2.9 without NDEBUG, so its assertions run, and WriterProxy's
// ownership assertions ask the kernel for the thread id, syscall(SYS_gettid), several times for every
// DATA and HEARTBEAT a reader receives: about 400 system calls a lockstep tick for the default team
// (measured with `strace -f -c escort-launch`), and 16 % of escort-world's CPU time under
// `perf record` on this paravirtualised machine, where every system call is dear. A thread's id never
// changes, so the first answer is kept per thread; every other system call number goes to libc.
//
// How: an executable's dynamic symbols come first in the lookup scope, and the linker exports a
// symbol the executable defines when a shared library it links (libfastrtps) refers to it. The forked
// child of a threaded process keeps the forking thread's cache, so pthread_atfork clears it there.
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
