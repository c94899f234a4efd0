// Dear ImGui's OpenGL3 renderer backend, compiled against glad.
//
// Debian's libimgui.a (1.86) already contains imgui_impl_opengl3.o, but built with its
// embedded imgl3w loader: ImGui_ImplOpenGL3_Init() calls imgl3wInit(), which dlopen()s
// libGL.so.1 and resolves through glXGetProcAddressARB. Under an OSMesa context those are
// GLVND dispatch stubs with no current GLX context, so its version query returns 0 and
// Init fails ("Failed to initialize OpenGL loader!"). Version 1.86 supports
// IMGUI_IMPL_OPENGL_LOADER_CUSTOM (the backend then includes no GL header and uses whatever
// GL declarations are visible), so the Debian-shipped backend source is compiled here from
// its system path (MEDIALOOP_IMGUI_OPENGL3_SOURCE, set by CMake; nothing is copied into the
// repository) with glad declared first. This object provides every ImGui_ImplOpenGL3_*
// symbol, so the archive's copy is never pulled in by the linker.
#include <glad/gl.h>

#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#include MEDIALOOP_IMGUI_OPENGL3_SOURCE
