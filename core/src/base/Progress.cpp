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
    long percent = done * 100 / total_;
    long last = lastReported_.load(std::memory_order_relaxed);
    if (percent > last && lastReported_.compare_exchange_strong(last, percent))
        cb_(stage_, std::min(1.0, double(done) / double(total_)));
}

void StageProgress::finish() {
    if (cb_) cb_(stage_, 1.0);
}

}  // namespace medialoop
