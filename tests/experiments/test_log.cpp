#include <gtest/gtest.h>

#include "scx/experiments/log.h"

using scx::experiments::formatDuration;

TEST(Log, DurationsReadAsSecondsMinutesOrHours) {
  EXPECT_EQ(formatDuration(0.0), "0 s");
  EXPECT_EQ(formatDuration(42.4), "42 s");
  EXPECT_EQ(formatDuration(59.6), "1 min 00 s");
  EXPECT_EQ(formatDuration(185.0), "3 min 05 s");
  EXPECT_EQ(formatDuration(3725.0), "1 h 02 min");
  EXPECT_EQ(formatDuration(-3.0), "0 s");
}
