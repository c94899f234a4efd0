#include "PlotScript.h"

#include "ExternalProgram.h"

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
    const ProgramRun run = runProgram({"/usr/bin/python3", script, dir});
    if (!run.started) {
        why = "cannot start python3";
        return false;
    }
    if (run.exitCode == 0) return true;
    if (run.exitCode == 3)
        why = "python3-matplotlib not found (apt-get install python3-matplotlib)";
    else if (run.exitCode == 127)
        why = "/usr/bin/python3 not found (apt-get install python3)";
    else
        why = "the plot script failed: " + script;
    return false;
}

}  // namespace medialoop::cli
