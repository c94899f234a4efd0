#pragma once
// One renderer for both back ends: draws the scene's layers into the current context's
// default framebuffer, pass by pass (layers/Layer.h: DrawPass), each pass in registry order.
// Knows nothing about GLFW or OSMesa, nor about any particular layer.
#include "Camera.h"
#include "ShaderProgram.h"
#include "layers/Scene.h"

#include <string>

namespace explorer {

struct ClipPlaneSettings {
    bool enabled = false;
    float azimuthDeg = 0.0f;    // plane normal direction
    float elevationDeg = 0.0f;
    float offset = 0.0f;        // along the normal from the box centre, in box half-diagonals
};

struct RenderSettings {
    glm::vec3 background{1.0f, 1.0f, 1.0f};
    // 0: transparent background (--transparent): cleared to (0, 0, 0, 0), OffscreenTarget::read
    // un-premultiplies.
    float backgroundAlpha = 1.0f;
    ClipPlaneSettings clip;
    float outerBoxScale = 1.5f;  // outer MA is clipped to this multiple of the bounding box
    float pointSize = 9.0f;
};

class Renderer {
public:
    Renderer() = default;
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Needs a current GL 3.3 context with glad loaded. Throws std::runtime_error.
    void init(const std::string& shaderDir);
    void reloadShaders();  // throws; keeps the old programs on failure
    // Clears the whole framebuffer (unless CLEAR is false: the second half of a side-by-side
    // view), then draws the scene in the columns [X0, X1) of a frame HEIGHT pixels high.
    void render(const Scene& scene, const Camera& camera, int x0, int x1, int height, const RenderSettings& s,
                bool clear = true);
    const std::string& shaderDir() const { return shaderDir_; }

    // World-space plane (n, d) with dot(n, x) + d >= 0 kept.
    static glm::vec4 clipPlane(const Scene& scene, const ClipPlaneSettings& c);

    // Translucent layers with weighted blended order-independent transparency (McGuire and
    // Bavoil 2013): accumulated in float targets of their own, then composited over the opaque
    // scene. Off (--no-oit, or when the target's depth cannot be copied): drawn blended in
    // triangle order, as before, which showed shards of a surface's far side over its near side.
    bool orderIndependentTransparency = true;

private:
    // The OIT pass's framebuffer: RGBA32F (sum of c a w; revealage), R32F (sum of a w) and a
    // depth buffer, the target's depth copied in before the translucent layers.
    struct OitTarget {
        GLuint fbo = 0, accum = 0, weight = 0, depth = 0, emptyVao = 0;
        int w = 0, h = 0;
        bool ensure(int w, int h);
        void release();
    };
    // Draws the visible translucent layers of SCENE through OIT into the viewport VP of the
    // current draw framebuffer (VIEW_PROJ: the frame's); false (nothing drawn) when the depth
    // cannot be copied.
    bool drawTransparentOit(const Scene& scene, DrawContext& ctx, const GLint vp[4], const glm::mat4& viewProj);

    std::string shaderDir_;
    ShaderProgram mesh_, line_, ball_, oit_;
    OitTarget oitTarget_;
    GLuint colormap_ = 0;
};

}  // namespace explorer
