#include "medialoop/base/Progress.h"
#include "medialoop/base/Errors.h"
#include <algorithm>

namespace medialoop {

StageProgress::StageProgress(std::string stage, long total, const ProgressCallback& cb, const CancelToken* cancel)
    : stage_(std::move(stage)), total_(total > 0 ? total : 1), cb_(cb), cancel_(cancel) {
    checkCancelled();
    if (cb_) cb_(stage_, 0.0);
}

void StageProgress::checkCancelled() const {
    if (cancel_ && cancel_->cancelled()) throw Cancelled();
}

void StageProgress::step(long n) {
    long done = done_.fetch_add(n, std::memory_order_relaxed) + n;
    checkCancelled();
    if (!cb_) return;
    const long percent = done * 100 / total_;
    if (percent <= lastReported_.load(std::memory_order_relaxed)) return;
    // Under the lock: a worker that claimed a percent could otherwise report after one that
    // claimed the next, and the stage would seem to go back (seen under ASan's slowdown).
    // A larger percent means a larger count, so the fractions reported only grow.
    std::lock_guard<std::mutex> lock(reporting_);
    if (percent <= lastReported_.load(std::memory_order_relaxed)) return;
    lastReported_.store(percent, std::memory_order_relaxed);
    cb_(stage_, std::min(1.0, double(done) / double(total_)));
}

void StageProgress::finish() {
    if (!cb_) return;
    std::lock_guard<std::mutex> lock(reporting_);
    cb_(stage_, 1.0);
}

}  // namespace medialoop
