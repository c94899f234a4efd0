#include "ExternalProgram.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace medialoop::cli {

ProgramRun runProgram(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log,
                      double timeoutSeconds) {
    using Clock = std::chrono::steady_clock;
    ProgramRun run;
    if (argv.empty()) return run;
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const auto t0 = Clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) return run;
    if (pid == 0) {
        const int out = ::open(log.empty() ? "/dev/null" : log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out >= 0) ::dup2(out, 1), ::dup2(out, 2);
        if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
        ::execv(args[0], args.data());
        ::_exit(127);
    }
    run.started = true;
    int status = 0;
    for (;;) {
        const pid_t done = ::waitpid(pid, &status, timeoutSeconds > 0 ? WNOHANG : 0);
        if (done == pid) break;
        if (done < 0) return run;
        if (std::chrono::duration<double>(Clock::now() - t0).count() > timeoutSeconds) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            run.timedOut = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    run.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (WIFEXITED(status)) run.exitCode = WEXITSTATUS(status);
    return run;
}

}  // namespace medialoop::cli
