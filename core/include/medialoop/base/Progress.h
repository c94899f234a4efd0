#pragma once
// Progress reporting and cooperative cancellation shared by every stage.
#include <atomic>
#include <mutex>
#include <functional>
#include <string>

namespace medialoop {

class CancelToken {
public:
    void cancel() { flag_.store(true, std::memory_order_relaxed); }
    bool cancelled() const { return flag_.load(std::memory_order_relaxed); }
    void reset() { flag_.store(false, std::memory_order_relaxed); }
private:
    std::atomic<bool> flag_{false};
};

// Called with the stage name and a fraction in [0, 1]; may be called from worker threads
// (StageProgress serialises nothing: the callback must be thread-safe).
using ProgressCallback = std::function<void(const std::string& stage, double fraction)>;

// Work-item counter for one stage: workers call step(); the callback fires about once a percent.
class StageProgress {
public:
    StageProgress(std::string stage, long total, const ProgressCallback& cb, const CancelToken* cancel);
    // Counts one finished item; throws Cancelled if cancellation was requested.
    void step(long n = 1);
    void finish();
    void checkCancelled() const;
private:
    std::string stage_;
    long total_;
    const ProgressCallback& cb_;
    const CancelToken* cancel_;
    std::atomic<long> done_{0};
    std::atomic<long> lastReported_{-1};
    std::mutex reporting_;  // one report at a time, so that fractions never go back
};

}  // namespace medialoop
