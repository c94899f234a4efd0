#include "Renderer.h"

#include "Colormap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace explorer {

bool Renderer::OitTarget::ensure(int nw, int nh) {
    // Grows only: the two halves of a side-by-side view ask for different sizes every frame.
    if (fbo && nw <= w && nh <= h) return true;
    nw = std::max(nw, w);
    nh = std::max(nh, h);
    release();
    w = nw;
    h = nh;
    glGenFramebuffers(1, &fbo);
    glGenTextures(1, &accum);
    glGenTextures(1, &weight);
    glGenRenderbuffers(1, &depth);
    glGenVertexArrays(1, &emptyVao);
    for (const GLuint t : {accum, weight}) {
        glBindTexture(GL_TEXTURE_2D, t);
        if (t == accum) glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
        else glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, w, h, 0, GL_RED, GL_FLOAT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, accum, 0);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, weight, 0);
    glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, buffers);
    const bool complete = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous));
    if (!complete) release();
    return complete;
}

void Renderer::OitTarget::release() {
    if (glAlive()) {
        if (fbo) glDeleteFramebuffers(1, &fbo);
        if (accum) glDeleteTextures(1, &accum);
        if (weight) glDeleteTextures(1, &weight);
        if (depth) glDeleteRenderbuffers(1, &depth);
        if (emptyVao) glDeleteVertexArrays(1, &emptyVao);
    }
    fbo = accum = weight = depth = emptyVao = 0;
    w = h = 0;
}

namespace {

// The layers' drawing calls for one frame: the mesh and line programs with the frame's
// view, projection, clipping plane and outer-MA box already set.
class FrameContext final : public DrawContext {
public:
    FrameContext(ShaderProgram& mesh, ShaderProgram& line, ShaderProgram& ball, const glm::mat4& view)
        : mesh_(mesh), line_(line), ball_(ball), view_(view) {}

    void mesh(const GpuMesh& m, const glm::vec3& color, float opacity, const MeshStyle& s) override {
        if (m.empty()) return;
        use(mesh_);
        mesh_.set("uModel", s.model);
        mesh_.set("uColor", glm::vec4(color, 1.0f));
        mesh_.set("uColorMode", s.colorMode);
        mesh_.set("uOpacity", opacity);
        mesh_.set("uFlatShading", s.flat ? 1 : 0);
        mesh_.set("uBoxClip", s.boxClip ? 1 : 0);
        if (s.colorMode == 2) {
            mesh_.set("uScalarMin", s.scalarMin);
            mesh_.set("uScalarMax", s.scalarMax);
            mesh_.set("uScalarLog", s.scalarLog ? 1 : 0);
        }
        if (s.colorMode == 3 || s.colorMode == 4) mesh_.set("uStripes", s.stripes);
        const bool transparent = opacity < 0.999f;
        glDepthMask(transparent ? GL_FALSE : GL_TRUE);
        m.draw();
        glDepthMask(GL_TRUE);
    }

    void lines(const GpuMesh& m, const glm::vec3& color, float opacity, const LineStyle& s) override {
        if (m.empty()) return;
        use(line_);
        line_.set("uColor", glm::vec4(color, 1.0f));
        line_.set("uColorMode", s.colorMode);
        line_.set("uOpacity", opacity);
        line_.set("uPointSize", s.pointSize);
        line_.set("uRoundPoints", s.roundPoints ? 1 : 0);
        line_.set("uDepthBias", s.depthBias);
        m.draw();
    }

    void spheres(const GpuSpheres& b, float opacity) override {
        if (b.empty()) return;
        use(ball_);
        ball_.set("uOpacity", opacity);
        glDepthMask(opacity < 0.999f ? GL_FALSE : GL_TRUE);
        b.draw(view_);
        glDepthMask(GL_TRUE);
    }

private:
    // Always bound again: the OIT pass switches programs outside this context.
    void use(const ShaderProgram& p) { p.use(); }
    ShaderProgram &mesh_, &line_, &ball_;
    glm::mat4 view_;
};

}  // namespace

Renderer::~Renderer() {
    if (colormap_ && glAlive()) glDeleteTextures(1, &colormap_);
    oitTarget_.release();
}

void Renderer::init(const std::string& shaderDir) {
    shaderDir_ = shaderDir;
    reloadShaders();

    const auto& lut = viridisLut();
    std::vector<unsigned char> texels(256 * 3);
    for (int i = 0; i < 256; ++i)
        for (int c = 0; c < 3; ++c) texels[std::size_t(i * 3 + c)] = (unsigned char)std::lround(lut[std::size_t(i)][c] * 255.0f);
    glGenTextures(1, &colormap_);
    glBindTexture(GL_TEXTURE_2D, colormap_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 256, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::reloadShaders() {
    mesh_.load(shaderDir_, "mesh");
    line_.load(shaderDir_, "line");
    ball_.load(shaderDir_, "ball");
    oit_.load(shaderDir_, "oit");
}

bool Renderer::drawTransparentOit(const Scene& scene, DrawContext& ctx, const GLint vp[4], const glm::mat4& viewProj) {
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    if (!oitTarget_.ensure(vp[0] + vp[2], vp[1] + vp[3])) return false;
    // The depth copy, the clears and the composite only over the scene box's rectangle on the
    // screen (the whole viewport if the eye is inside it): under llvmpipe each full-view pass
    // of float targets costs milliseconds.
    GLint x = vp[0], y = vp[1], w = vp[2], h = vp[3];
    {
        float x0 = 1.0f, y0 = 1.0f, x1 = -1.0f, y1 = -1.0f;
        bool behind = false;
        for (int k = 0; k < 8; ++k) {
            const glm::vec4 c = viewProj * glm::vec4(k & 1 ? scene.hi.x : scene.lo.x, k & 2 ? scene.hi.y : scene.lo.y,
                                                     k & 4 ? scene.hi.z : scene.lo.z, 1.0f);
            if (c.w <= 1e-6f) {
                behind = true;
                break;
            }
            x0 = std::min(x0, c.x / c.w), x1 = std::max(x1, c.x / c.w);
            y0 = std::min(y0, c.y / c.w), y1 = std::max(y1, c.y / c.w);
        }
        if (!behind) {
            const auto px = [&](float ndc, GLint o, GLint size) {
                return GLint(std::clamp(std::floor(float(o) + 0.5f * (ndc + 1.0f) * float(size)), float(o), float(o + size)));
            };
            const GLint ax = std::max(vp[0], px(x0, vp[0], vp[2]) - 2), bx = std::min(vp[0] + vp[2], px(x1, vp[0], vp[2]) + 3);
            const GLint ay = std::max(vp[1], px(y0, vp[1], vp[3]) - 2), by = std::min(vp[1] + vp[3], px(y1, vp[1], vp[3]) + 3);
            if (bx <= ax || by <= ay) return true;  // off the screen: nothing to draw
            x = ax, y = ay, w = bx - ax, h = by - ay;
        }
    }
    while (glGetError() != GL_NO_ERROR) {
    }
    // The opaque scene's depth, so that it hides the translucent fragments behind it (a
    // multisampled target's resolved to one sample).
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(target));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, oitTarget_.fbo);
    glBlitFramebuffer(x, y, x + w, y + h, x, y, x + w, y + h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    if (glGetError() != GL_NO_ERROR) {
        std::fprintf(stderr, "medialoop-explorer: the depth buffer cannot be copied: translucent layers in triangle order\n");
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
        return false;
    }
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    const GLfloat accum0[4] = {0.0f, 0.0f, 0.0f, 1.0f}, weight0[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, accum0);
    glClearBufferfv(GL_COLOR, 1, weight0);
    glDisable(GL_SCISSOR_TEST);
    // Sums in colour, the product of (1 - a) in target 0's alpha (both targets blend alike; the
    // weight target's alpha is unused).
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
    for (ShaderProgram* p : {&mesh_, &ball_}) {
        p->use();
        p->set("uOit", 1);
    }
    for (const auto& l : scene.layers())
        if (l->visible && l->transparent()) l->draw(DrawPass::Surfaces, ctx, scene);
    for (ShaderProgram* p : {&mesh_, &ball_}) {
        p->use();
        p->set("uOit", 0);
    }
    // Composite over the opaque scene (premultiplied "over").
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    oit_.use();
    oit_.set("uAccum", 1);
    oit_.set("uWeight", 2);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, oitTarget_.accum);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, oitTarget_.weight);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    glBindVertexArray(oitTarget_.emptyVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    return true;
}

glm::vec4 Renderer::clipPlane(const Scene& scene, const ClipPlaneSettings& c) {
    const float az = glm::radians(c.azimuthDeg), el = glm::radians(c.elevationDeg);
    const glm::vec3 n(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const glm::vec3 centre = 0.5f * (scene.lo + scene.hi);
    const float r = 0.5f * glm::length(scene.hi - scene.lo);
    const glm::vec3 p = centre + c.offset * r * n;
    // keep the half-space behind the plane: dot(-n, x - p) >= 0
    return glm::vec4(-n, glm::dot(n, p));
}

void Renderer::render(const Scene& scene, const Camera& cam, int x0, int fullW, int h, const RenderSettings& s,
                      bool clear) {
    glViewport(0, 0, fullW, h);
    if (clear) {
        // A transparent background is black at alpha 0: the colour buffer then holds
        // premultiplied colour, which the MSAA resolve averages correctly.
        const float a = s.backgroundAlpha;
        glClearColor(s.background.r * a, s.background.g * a, s.background.b * a, a);
        glClearDepth(1.0);
        glDepthMask(GL_TRUE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    if (!scene.hasGeometry) return;
    const int w = std::max(fullW - x0, 16);
    glViewport(fullW - w, 0, w, h);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    // Alpha accumulates as coverage (a + (1 - a) dst), so a translucent surface over a
    // transparent background keeps its own opacity in the PNG.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_PROGRAM_POINT_SIZE);
    if (s.clip.enabled)
        glEnable(GL_CLIP_DISTANCE0);
    else
        glDisable(GL_CLIP_DISTANCE0);
    // The outer-MA box (shaders/mesh.vert writes 1 where a mesh is not box-clipped).
    for (int i = 1; i <= 6; ++i) glEnable(GLenum(GL_CLIP_DISTANCE0 + i));

    const glm::mat4 view = cam.view();
    const glm::mat4 proj = cam.projection(float(w) / float(std::max(h, 1)));
    // Mesa's llvmpipe clips by gl_ClipDistance even when GL_CLIP_DISTANCE0 is off, so a
    // disabled plane is one that keeps everything.
    const glm::vec4 plane = s.clip.enabled ? clipPlane(scene, s.clip) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const glm::mat4 identity(1.0f);
    const glm::vec3 centre = 0.5f * (scene.lo + scene.hi), half = 0.5f * (scene.hi - scene.lo);

    mesh_.use();
    mesh_.set("uView", view);
    mesh_.set("uProj", proj);
    mesh_.set("uClipPlane", plane);
    mesh_.set("uColormap", 0);
    mesh_.set("uScalarMin", 0.0f);
    mesh_.set("uScalarMax", 1.0f);
    mesh_.set("uScalarLog", 0);
    mesh_.set("uBoxMin", centre - s.outerBoxScale * half);
    mesh_.set("uBoxMax", centre + s.outerBoxScale * half);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, colormap_);
    line_.use();
    line_.set("uModel", identity);
    line_.set("uView", view);
    line_.set("uProj", proj);
    line_.set("uClipPlane", plane);

    // The balls' programs: the plane in view space (a plane maps by the inverse transpose) and
    // the window depth of a view z.
    ball_.use();
    ball_.set("uView", view);
    ball_.set("uProj", proj);
    ball_.set("uClipPlaneView", glm::transpose(glm::inverse(view)) * plane);
    ball_.set("uDepthMap", glm::vec2(-proj[2][2], -proj[3][2]));

    FrameContext ctx(mesh_, line_, ball_, view);
    ctx.pointSize = s.pointSize;
    const auto& layers = scene.layers();
    // Surfaces: opaque layers first, then transparent ones (without depth writes), each in
    // registry order.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    for (const auto& l : layers)
        if (l->visible && !l->transparent()) l->draw(DrawPass::Surfaces, ctx, scene);
    bool anyTransparent = false;
    for (const auto& l : layers) anyTransparent = anyTransparent || (l->visible && l->transparent());
    if (anyTransparent) {
        GLint vp[4];
        glGetIntegerv(GL_VIEWPORT, vp);
        if (!orderIndependentTransparency || !drawTransparentOit(scene, ctx, vp, proj * view)) {
            orderIndependentTransparency = false;
            for (const auto& l : layers)
                if (l->visible && l->transparent()) l->draw(DrawPass::Surfaces, ctx, scene);
        }
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    for (const DrawPass pass : {DrawPass::Wireframes, DrawPass::Features, DrawPass::Overlay})
        for (const auto& l : layers)
            if (l->visible) l->draw(pass, ctx, scene);
    for (int i = 1; i <= 6; ++i) glDisable(GLenum(GL_CLIP_DISTANCE0 + i));  // ImGui writes none
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace explorer
