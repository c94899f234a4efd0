#pragma once
// The step controls of the explorer's replays (sphere growth, eps recursion): play/pause,
// -/+ and a step slider in one row, and the timer that advances a playing replay.
#include <chrono>
#include <functional>

namespace explorer {

struct ReplayClock {
    using Clock = std::chrono::steady_clock;
    bool playing = false;
    Clock::time_point lastAdvance{};
    // While playing: true once every STEP_SECONDS (the caller then advances one step).
    bool due(double stepSeconds);
};

// ImGui row; ID makes the widgets' labels unique. SET_STEP(k) is called for a new step k in
// [0, LAST_STEP]; pressing play at the last step starts again from 0. Any manual step pauses.
void replayControls(const char* id, int step, int lastStep, ReplayClock& clock, const std::function<void(int)>& setStep);

}  // namespace explorer
