// The teardown watchdog of ~Participant (dds.cpp): a teardown that hangs (the Fast DDS 2.9 race in
// writer deletion) ends the process with a failure exit code, never 0, and says why; one that
// finishes in time leaves the process alone. The watchdog runs in a forked child (a death test).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "escort/wire/dds.hpp"

using namespace std::chrono_literals;

namespace {
[[noreturn]] void hangForever() {
  for (;;) std::this_thread::sleep_for(1h);
}
}  // namespace

TEST(TeardownWatchdog, aHungTeardownExitsWithFailure) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  static_assert(escort::wire::kExitTeardownHung != 0, "a cut teardown must not look like success");
  EXPECT_EXIT(escort::wire::teardownWithWatchdog(hangForever, 50ms, "deleting participant 'test'"),
              ::testing::ExitedWithCode(escort::wire::kExitTeardownHung),
              "deleting participant 'test' did not finish in 50 ms");
}

TEST(TeardownWatchdog, aTeardownInTimeReturns) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        bool ran = false;
        escort::wire::teardownWithWatchdog([&] { ran = true; }, 10s, "deleting participant 'test'");
        std::_Exit(ran ? 0 : 3);
      },
      ::testing::ExitedWithCode(0), "");
}
