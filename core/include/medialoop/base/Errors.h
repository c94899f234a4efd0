#pragma once
#include <stdexcept>
#include <string>

namespace medialoop {

// Bad user input (file, mesh, parameter). The CLI prints what() on one line and exits 2.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Thrown from inside a stage when its CancelToken fires.
struct Cancelled : std::runtime_error {
    Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace medialoop
