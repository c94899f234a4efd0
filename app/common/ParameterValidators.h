#pragma once
// CLI11 validators over core's parameter ranges (base/Parameters.h), shared by the command
// line tool and the explorer: the bounds come from core, the message names the flag.
#include "medialoop/base/Parameters.h"

#include <CLI/CLI.hpp>

namespace medialoop::cli {

CLI::Validator rangeOf(const IntRange& r);
CLI::Validator epsRange();

}  // namespace medialoop::cli
