#pragma once
// The only GL header the explorer includes: glad, generated into the build tree at build time
// (see CMakeLists.txt). Functions are resolved per context through loadGl().
#include <glad/gl.h>

namespace explorer {

using GlProcLoader = GLADloadfunc;

// Loads every GL 3.3 core entry point through LOADER (glfwGetProcAddress or
// OSMesaGetProcAddress) for the current context. Returns the GL version as major*10+minor,
// or 0 if the context does not provide OpenGL 3.3.
int loadGl(GlProcLoader loader);

// True while a context loaded by loadGl() exists; the contexts clear it when they are
// destroyed, so that GL objects outliving their context (GpuMesh, programs, textures in the
// Explorer, destroyed after the context at exit) are dropped without GL calls into an
// unloaded driver.
bool glAlive();
void setGlAlive(bool alive);

}  // namespace explorer
