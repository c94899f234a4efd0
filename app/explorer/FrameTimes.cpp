#include "FrameTimes.h"

#include <algorithm>

namespace explorer {

void FrameTimes::record(double workMs, Clock::time_point now) {
    frames_.push_back({now, workMs});
    // Keep the window plus one frame: the last frame stays when the window is idle.
    while (frames_.size() > 1 && now - frames_.front().at > kWindow) frames_.pop_front();
}

double FrameTimes::averageMs(Clock::time_point now) const {
    double sum = 0;
    int n = 0;
    for (const Frame& f : frames_)
        if (now - f.at <= kWindow) sum += f.ms, ++n;
    if (n == 0) return frames_.empty() ? 0.0 : frames_.back().ms;
    return sum / n;
}

double FrameTimes::maxMs(Clock::time_point now) const {
    double m = 0;
    bool any = false;
    for (const Frame& f : frames_)
        if (now - f.at <= kWindow) m = std::max(m, f.ms), any = true;
    return any ? m : (frames_.empty() ? 0.0 : frames_.back().ms);
}

}  // namespace explorer
