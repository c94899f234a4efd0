#pragma once
// Where the explorer finds its run-time data (GLSL shaders, the panel's asset meshes): next
// to an installed binary first (<exe dir>/../share/medialoop/<what>, the layout `cmake
// --install` writes), then the source tree compiled in (a build that was not installed).
#include <string>

namespace explorer {

// <exe dir>/../share/medialoop/SUBDIR if it holds PROBE_FILE, else FALLBACK.
std::string dataDir(const std::string& subdir, const std::string& probeFile, const std::string& fallback);

inline std::string defaultShaderDir() { return dataDir("shaders", "mesh.vert", MEDIALOOP_SHADER_DIR); }
inline std::string defaultAssetsDir() { return dataDir("assets", "hand480.off", MEDIALOOP_ASSETS_DIR); }

}  // namespace explorer
