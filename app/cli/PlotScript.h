#pragma once
// The commands' plots: a python3-matplotlib script (scripts/plot_*.py) run on the output folder.
#include <string>

namespace medialoop::cli {

// Runs /usr/bin/python3 SCRIPT DIR (no shell: paths pass as they are), or the script named by
// the environment variable ENV_OVERRIDE if set. False, with WHY, if the script is missing,
// matplotlib is not installed (the scripts exit 3) or the script fails; never throws.
bool runPlotScript(const std::string& script, const char* envOverride, const std::string& dir, std::string& why);

}  // namespace medialoop::cli
