// The syscall(SYS_gettid) cache of idl/src/tid_cache.cpp: interposed for Fast DDS, each thread
// gets its own id, a forked child its own, and every other system call still reaches the kernel.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>
#include <vector>

namespace escort::wire::detail {
int tidCacheAnchor();
}

TEST(TidCache, isTheSyscallEveryLibrarySees) {
  ASSERT_EQ(escort::wire::detail::tidCacheAnchor(), 1);
  void* first = dlsym(RTLD_DEFAULT, "syscall");
  void* libc = dlsym(RTLD_NEXT, "syscall");
  ASSERT_NE(first, nullptr);
  ASSERT_NE(libc, nullptr);
  EXPECT_NE(first, libc) << "libc's syscall() is not interposed: libfastrtps would ask the kernel";
}

TEST(TidCache, givesEachThreadItsOwnId) {
  EXPECT_EQ(syscall(SYS_gettid), static_cast<long>(gettid()));
  EXPECT_EQ(syscall(SYS_gettid), static_cast<long>(getpid()));  // the main thread
  std::vector<long> cached(4), real(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] {
      for (int k = 0; k < 3; ++k) cached[i] = syscall(SYS_gettid);
      real[i] = gettid();
    });
  for (auto& t : threads) t.join();
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(cached[i], real[i]);
    EXPECT_NE(cached[i], static_cast<long>(getpid()));
  }
}

TEST(TidCache, aForkedChildHasItsOwnId) {
  const long parent = syscall(SYS_gettid);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) _exit(syscall(SYS_gettid) == getpid() && syscall(SYS_gettid) != parent ? 0 : 1);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

TEST(TidCache, passesOtherCallsToTheKernel) {
  EXPECT_EQ(syscall(SYS_getpid), static_cast<long>(getpid()));
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const char msg[] = "escort";
  EXPECT_EQ(syscall(SYS_write, fds[1], msg, sizeof msg), static_cast<long>(sizeof msg));
  char buf[sizeof msg] = {};
  EXPECT_EQ(syscall(SYS_read, fds[0], buf, sizeof buf), static_cast<long>(sizeof msg));
  EXPECT_STREQ(buf, msg);
  EXPECT_EQ(syscall(SYS_close, fds[0]), 0);
  EXPECT_EQ(syscall(SYS_close, fds[1]), 0);
  EXPECT_EQ(syscall(SYS_close, fds[1]), -1);  // errors come back as from libc
  EXPECT_EQ(errno, EBADF);
}
