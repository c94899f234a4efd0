#pragma once
// Files appear whole or not at all: written to a temporary beside the target, then renamed
// over it, so a crash or a full disk mid-write never leaves a file that looks complete.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace medialoop {

// Temporary name beside PATH that keeps its extension (some writers pick the format by it);
// it holds the writer's process id, so that a later run can tell a leftover (below).
std::string temporaryPathFor(const std::string& path);

// Whether NAME is one of this process's or another's temporaries ("." NAME ".tmp" PID ...) or
// staging folders (".medialoop-tmp-" PID "-" ...), and the PID it holds (0 if none).
long writerProcessOf(const std::string& name);

// Removes the temporaries and staging folders in DIR whose writer is no longer running (a run
// killed by SIGKILL or a power cut leaves them; nothing else can).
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
