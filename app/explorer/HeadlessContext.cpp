#include "Contexts.h"

#include "Gl.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace explorer {

namespace {
bool g_glAlive = false;
}  // namespace

bool glAlive() { return g_glAlive; }
void setGlAlive(bool alive) { g_glAlive = alive; }

int loadGl(GlProcLoader loader) {
    const int version = gladLoadGL(loader);
    if (!version) return 0;
    const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major * 10 + minor < 33) return 0;
    g_glAlive = true;
    return major * 10 + minor;
}

HeadlessContext::HeadlessContext(int width, int height) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) throw std::runtime_error("OSMesa cannot create an OpenGL 3.3 core context");
    ctx_ = ctx;
    buffer_.resize(std::size_t(width) * std::size_t(height) * 4);
    if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
        OSMesaDestroyContext(ctx);
        ctx_ = nullptr;
        throw std::runtime_error("OSMesaMakeCurrent failed");
    }
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    if (!loadGl(reinterpret_cast<GlProcLoader>(OSMesaGetProcAddress))) {
        OSMesaDestroyContext(ctx);
        ctx_ = nullptr;
        throw std::runtime_error("glad cannot load OpenGL 3.3 through OSMesaGetProcAddress");
    }
}

HeadlessContext::~HeadlessContext() {
    setGlAlive(false);
    if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

std::string HeadlessContext::glInfo() const {
    return std::string("OSMesa: ") + reinterpret_cast<const char*>(glGetString(GL_VERSION)) + ", " +
           reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

}  // namespace explorer
