// The panel's frame average is over the last second (FrameTimes.h): it followed the last 120
// frames, which under event-driven redraw span minutes (96 ms shown while frames took 7 ms).
#include "FrameTimes.h"

#include <gtest/gtest.h>

using explorer::FrameTimes;
using namespace std::chrono_literals;

TEST(FrameTimes, TheAverageIsOfTheLastSecondNotOfOldSlowFrames) {
    FrameTimes f;
    const auto t0 = FrameTimes::Clock::now();
    for (int i = 0; i < 100; ++i) f.record(96.0, t0 + i * 10ms);  // a slow second
    EXPECT_NEAR(f.averageMs(t0 + 1s), 96.0, 1e-9);
    // Idle for a minute, then a few fast frames.
    const auto t1 = t0 + 60s;
    for (int i = 0; i < 5; ++i) f.record(6.7, t1 + i * 16ms);
    EXPECT_NEAR(f.averageMs(t1 + 100ms), 6.7, 1e-9);
    EXPECT_NEAR(f.maxMs(t1 + 100ms), 6.7, 1e-9);
    // Long after the last frame: that frame, not zero.
    EXPECT_NEAR(f.averageMs(t1 + 30s), 6.7, 1e-9);
    EXPECT_NEAR(FrameTimes().averageMs(t1), 0.0, 1e-12);
}
