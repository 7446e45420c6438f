#include <csignal>

#include <gtest/gtest.h>

#include "scx/experiments/interrupt.h"

using scx::experiments::InterruptGuard;
using scx::experiments::interruptSignal;

namespace {
volatile std::sig_atomic_t g_before = 0;
void countBefore(int) { g_before = g_before + 1; }
}  // namespace

// Inside a guard a signal is a request (the process lives on and the flag names it); a second,
// different one does not replace the first; afterwards the old handler is back.
TEST(Interrupt, ASignalIsARequestWhileAGuardLives) {
  std::signal(SIGTERM, countBefore);
  {
    const InterruptGuard guard;
    EXPECT_EQ(interruptSignal(), 0);
    std::raise(SIGINT);
    EXPECT_EQ(interruptSignal(), SIGINT);
    std::raise(SIGTERM);
    EXPECT_EQ(interruptSignal(), SIGINT);
    EXPECT_EQ(g_before, 0);
  }
  std::raise(SIGTERM);
  EXPECT_EQ(g_before, 1);
  std::signal(SIGTERM, SIG_DFL);
  const InterruptGuard fresh;
  EXPECT_EQ(interruptSignal(), 0);
}

// The same signal twice ends the process as that signal does (Ctrl-C twice).
TEST(Interrupt, TheSameSignalTwiceEndsTheProcess) {
  EXPECT_EXIT(
      {
        const InterruptGuard guard;
        std::raise(SIGINT);
        std::raise(SIGINT);
        std::exit(0);
      },
      testing::KilledBySignal(SIGINT), "");
}
