#pragma once
// Which edited parameters make the shown result out of date, and the panel's auto-run: a
// rerun once the edited parameters have stayed unchanged for a short while (a slider drag
// or typing in the mesh field starts one run at the end, not one per frame).
#include "medialoop/pipeline/Pipeline.h"

#include <chrono>
#include <memory>

namespace explorer {

// True when a run with B would compute the same result as one with A (every parameter the
// pipeline reads; the threads and cache folder change only how fast).
bool sameRun(const medialoop::PipelineParams& a, const medialoop::PipelineParams& b);

class AutoRun {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr std::chrono::milliseconds kDebounce{400};

    bool enabled = false;
    // Called once a frame with the panel's parameters; remembers when they last changed.
    void observe(const medialoop::PipelineParams& edited, Clock::time_point now);
    // True when enabled, EDITED differ from what was last run (REQUESTED, may be null) and have
    // been unchanged for kDebounce.
    bool due(const medialoop::PipelineParams& edited, const medialoop::PipelineParams* requested,
             Clock::time_point now) const;
    // True while a change waits for its debounce (the window keeps drawing frames).
    bool pending(const medialoop::PipelineParams& edited, const medialoop::PipelineParams* requested) const;

private:
    std::unique_ptr<medialoop::PipelineParams> last_;
    Clock::time_point changedAt_{};
};

}  // namespace explorer
