#pragma once
// Files appear whole or not at all: written to a temporary beside the target, then renamed
// over it, so a crash or a full disk mid-write never leaves a file that looks complete.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace medialoop {

// Temporary name beside PATH that keeps its extension (some writers pick the format by it);
// it holds the writer's tag (below), so that a later run can tell a leftover.
std::string temporaryPathFor(const std::string& path);

// "PID@HOST" for process PID of this machine: temporaries and staging folders carry it, so that
// a folder shared by several machines (a cluster's home) never loses a running writer's files.
std::string writerTag(long pid);

// The process id in NAME if it is a temporary ("." FILE ".tmp" TAG ...) or a staging folder
// (".medialoop-tmp-" TAG "+" ...) written on this machine; 0 otherwise.
long writerProcessOf(const std::string& name);

// Removes the temporaries and staging folders in DIR that this machine's processes wrote and
// that are no longer running (a run killed by SIGKILL or a power cut leaves them).
void removeStaleTemporaries(const std::string& dir);

// Calls WRITE(tmp) to produce the file at a temporary path, then renames it to PATH.
// WRITE returns false on failure; then the temporary is removed and InputError names PATH.
void writeFileAtomically(const std::string& path, const std::function<bool(const std::string& tmp)>& write);

// Same, for bytes already in memory.
void writeTextFile(const std::string& path, const std::string& text);

// Several files, all or none: every temporary is written before the first rename, so a
// failure (a full disk, a folder that cannot be written) leaves none of them behind.
void writeTextFiles(const std::vector<std::pair<std::string, std::string>>& pathAndText);

}  // namespace medialoop
