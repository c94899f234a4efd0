#pragma once
// Files appear whole or not at all: written to a temporary beside the target, then renamed
// over it, so a crash or a full disk mid-write never leaves a file that looks complete.
#include <functional>
#include <string>

namespace medialoop {

// Temporary name beside PATH that keeps its extension (some writers pick the format by it).
std::string temporaryPathFor(const std::string& path);

// Calls WRITE(tmp) to produce the file at a temporary path, then renames it to PATH.
// WRITE returns false on failure; then the temporary is removed and InputError names PATH.
void writeFileAtomically(const std::string& path, const std::function<bool(const std::string& tmp)>& write);

// Same, for bytes already in memory.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace medialoop
