#include "WorkerPriority.h"

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace explorer {

namespace {

long threadId() { return long(::syscall(SYS_gettid)); }

std::string threadName(const std::string& dir) {
    std::ifstream in(dir + "/comm");
    std::string s;
    std::getline(in, s);
    return s;
}

}  // namespace

int currentThreadNice() {
    errno = 0;
    return ::getpriority(PRIO_PROCESS, id_t(threadId()));
}

WorkerPriority::WorkerPriority(int nice) : nice_(std::max(nice, currentThreadNice())), ui_(threadId()) {}

int WorkerPriority::sweep() {
    namespace fs = std::filesystem;
    std::error_code ec;
    const std::string program = threadName("/proc/self/task/" + std::to_string(long(::getpid())));
    int n = 0;
    for (const fs::directory_entry& e : fs::directory_iterator("/proc/self/task", ec)) {
        const long tid = std::strtol(e.path().filename().c_str(), nullptr, 10);
        if (tid <= 0 || tid == ui_ || !seen_.insert(tid).second) continue;
        // A thread may still carry the program's name for a moment after it starts, before
        // its library names it (llvmpipe names its threads as it creates them, before use).
        if (threadName(e.path().string()) != program) continue;
        if (::setpriority(PRIO_PROCESS, id_t(tid), nice_) == 0) lowered_.insert(tid), ++n;
    }
    return n;
}

}  // namespace explorer
