#pragma once
// Running the medialoop command line tool (MEDIALOOP_CLI, compiled in) from a test.
#include "support/TestFiles.h"

#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace mltest {

inline std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct CliResult {
    int exitCode = -1;  // -1: killed by a signal
    std::string out, err;
};

// Runs `medialoop ARGS` (ARGS as the shell reads them: quote paths with shellQuote) with no
// standard input, capturing stdout and stderr.
inline CliResult runCli(const std::string& args) {
    static int counter = 0;
    static const TempDir scratch("cli-runs");  // the process's captured outputs
    const std::string n = std::to_string(counter++);
    const fs::path out = scratch.path / ("stdout" + n), err = scratch.path / ("stderr" + n);
    const std::string cmd = shellQuote(MEDIALOOP_CLI) + " " + args + " >" + shellQuote(out.string()) + " 2>" +
                            shellQuote(err.string()) + " </dev/null";
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

// Runs `medialoop -q ARGS` and returns its exit code; stderr goes to ERR if given.
inline int runQuiet(const std::string& args, const fs::path& err = "/dev/null") {
    const std::string cmd =
        shellQuote(MEDIALOOP_CLI) + " -q " + args + " > /dev/null 2> " + shellQuote(err.string()) + " </dev/null";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace mltest
