#pragma once
// Frame times over the last second of frames (not the last N frames: when the window draws
// only on events, N frames can span minutes and the average would show old, slow frames).
#include <chrono>
#include <deque>

namespace explorer {

class FrameTimes {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr std::chrono::milliseconds kWindow{1000};

    // A frame that took WORK_MS of the main thread's time (not the time it waited for
    // events), finished at NOW.
    void record(double workMs, Clock::time_point now);
    // Over the frames finished within kWindow before NOW (the last frame if none).
    double averageMs(Clock::time_point now) const;
    double maxMs(Clock::time_point now) const;

private:
    struct Frame {
        Clock::time_point at;
        double ms;
    };
    std::deque<Frame> frames_;
};

}  // namespace explorer
