#pragma once
// The window's pipeline runs below the UI thread (issue 23: frames of 112-230 ms while a stage
// computed on 2 cores). sweep() gives every thread of the process that has no name of its own
// (the PipelineWorker threads and TBB's workers: their name is the program's), other than the
// thread that made this object (the UI thread), nice NICE (Linux setpriority of its thread id).
// Threads named by a library keep theirs: the GL driver's rasteriser threads (llvmpipe-N) draw
// the UI's frames. The scheduler then gives the UI the cores first and the pipeline still uses
// every core the UI leaves idle. TBB starts its workers lazily and oneTBB's observers only see
// their own thread's arena, so the window calls sweep() once a frame (a few /proc reads).
#include <set>

namespace explorer {

class WorkerPriority {
public:
    explicit WorkerPriority(int nice = 10);  // never above the calling thread's own nice
    // Nices the threads not seen before; returns how many it niced.
    int sweep();
    int threadsLowered() const { return int(lowered_.size()); }
    int nice() const { return nice_; }

private:
    int nice_;
    long ui_;
    std::set<long> seen_, lowered_;
};

// This thread's nice value (getpriority of its thread id).
int currentThreadNice();

}  // namespace explorer
