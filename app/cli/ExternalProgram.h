#pragma once
// Running another program (a plot script, a baseline such as Q-MAT) without a shell: the
// arguments pass as they are.
#include <string>
#include <vector>

namespace medialoop::cli {

struct ProgramRun {
    bool started = false;
    bool timedOut = false;
    int exitCode = -1;  // -1: killed by a signal (or not started)
    double seconds = 0;
};

// ARGV[0] is the program's path. CWD (empty: this process's) is its working folder; its stdout
// and stderr go to LOG (empty: /dev/null). After TIMEOUT_SECONDS (> 0) it is killed.
ProgramRun runProgram(const std::vector<std::string>& argv, const std::string& cwd = {}, const std::string& log = {},
                      double timeoutSeconds = 0);

}  // namespace medialoop::cli
