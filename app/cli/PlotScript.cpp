#include "PlotScript.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace medialoop::cli {

bool runPlotScript(const std::string& builtIn, const char* envOverride, const std::string& dir, std::string& why) {
    const char* env = envOverride ? std::getenv(envOverride) : nullptr;
    const std::string script = env && *env ? env : builtIn;
    if (!std::filesystem::exists(script)) {
        why = "plot script not found: " + script;
        return false;
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
        why = "cannot start python3";
        return false;
    }
    if (pid == 0) {
        const int devnull = ::open("/dev/null", O_WRONLY);
        if (devnull >= 0) ::dup2(devnull, 1), ::dup2(devnull, 2);
        ::execl("/usr/bin/python3", "python3", script.c_str(), dir.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 3)
        why = "python3-matplotlib not found (apt-get install python3-matplotlib)";
    else if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
        why = "/usr/bin/python3 not found (apt-get install python3)";
    else
        why = "the plot script failed: " + script;
    return false;
}

}  // namespace medialoop::cli
