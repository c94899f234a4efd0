#pragma once
// Shared by the libFuzzer targets: a private scratch folder, writing the input to a file
// there, and the verdict on how a call ended. medialoop::InputError is the expected outcome
// of bad input; any other exception is a finding (printed, then abort() so that libFuzzer
// saves the input), as are crashes and sanitizer reports.
#include "medialoop/base/Errors.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>
#include <unistd.h>

namespace fuzz {

// One folder per process (libFuzzer's -fork/-jobs run several), removed at exit. Never
// destroyed itself, so that the exit handler can still read it.
inline const std::string& scratchDir() {
    static const std::string* dir = [] {
        auto* d = new std::string(std::filesystem::temp_directory_path().string() + "/medialoop-fuzz-XXXXXX");
        if (!mkdtemp(d->data())) {
            std::perror("mkdtemp");
            std::abort();
        }
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(scratchDir(), ec);
        });
        return d;
    }();
    return *dir;
}

inline void writeFile(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out.flush()) {
        std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
        std::abort();
    }
}

// Runs F; returns normally on success or InputError, aborts on anything else.
template <class F> void expectOnlyInputErrors(const char* what, F&& f) {
    try {
        f();
    } catch (const medialoop::InputError&) {
        // expected: bad input named in one line
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz finding: %s threw %s (not InputError): %s\n", what, typeid(e).name(), e.what());
        std::abort();
    } catch (...) {
        std::fprintf(stderr, "fuzz finding: %s threw a non-std exception\n", what);
        std::abort();
    }
}

}  // namespace fuzz
