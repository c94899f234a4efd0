#include "Renderer.h"

#include "Colormap.h"

#include "medialoop/mesh/ShapeGenerators.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace explorer {

using namespace medialoop;

Renderer::~Renderer() {
    if (colormap_) glDeleteTextures(1, &colormap_);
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

    const TriMesh ico = makeIcosphere(3);
    std::vector<Vertex> v;
    for (const Tri& t : ico.faces)
        for (int c = 0; c < 3; ++c) {
            Vertex x;
            const Vec3& p = ico.points[std::size_t(t[std::size_t(c)])];
            x.pos = glm::normalize(glm::vec3(float(p.x()), float(p.y()), float(p.z())));
            x.normal = x.pos;
            v.push_back(x);
        }
    sphere_.upload(v, GL_TRIANGLES);
}

void Renderer::reloadShaders() {
    mesh_.load(shaderDir_, "mesh");
    line_.load(shaderDir_, "line");
}

glm::vec4 Renderer::clipPlane(const Layers& layers, const ClipPlaneSettings& c) {
    const float az = glm::radians(c.azimuthDeg), el = glm::radians(c.elevationDeg);
    const glm::vec3 n(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const glm::vec3 centre = 0.5f * (layers.lo + layers.hi);
    const float r = 0.5f * glm::length(layers.hi - layers.lo);
    const glm::vec3 p = centre + c.offset * r * n;
    // keep the half-space behind the plane: dot(-n, x - p) >= 0
    return glm::vec4(-n, glm::dot(n, p));
}

void Renderer::render(const Layers& L, const Camera& cam, int x0, int fullW, int h, const RenderSettings& s) {
    glViewport(0, 0, fullW, h);
    glClearColor(s.background.r, s.background.g, s.background.b, 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!L.hasGeometry) return;
    const int w = std::max(fullW - x0, 16);
    glViewport(fullW - w, 0, w, h);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_PROGRAM_POINT_SIZE);
    if (s.clip.enabled)
        glEnable(GL_CLIP_DISTANCE0);
    else
        glDisable(GL_CLIP_DISTANCE0);

    const glm::mat4 view = cam.view();
    const glm::mat4 proj = cam.projection(float(w) / float(std::max(h, 1)));
    // Mesa's llvmpipe clips by gl_ClipDistance even when GL_CLIP_DISTANCE0 is off, so a
    // disabled plane is one that keeps everything.
    const glm::vec4 plane = s.clip.enabled ? clipPlane(L, s.clip) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const glm::mat4 identity(1.0f);

    const glm::vec3 centre = 0.5f * (L.lo + L.hi), half = 0.5f * (L.hi - L.lo);
    const glm::vec3 boxLo = centre - s.outerBoxScale * half, boxHi = centre + s.outerBoxScale * half;

    mesh_.use();
    mesh_.set("uView", view);
    mesh_.set("uProj", proj);
    mesh_.set("uClipPlane", plane);
    mesh_.set("uColormap", 0);
    mesh_.set("uScalarMin", L.lfsMin);
    mesh_.set("uScalarMax", L.lfsMax);
    mesh_.set("uScalarLog", L.lfsLog ? 1 : 0);
    mesh_.set("uBoxMin", boxLo);
    mesh_.set("uBoxMax", boxHi);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, colormap_);

    auto drawMesh = [&](const GpuMesh& m, const Layer& layer, int colorMode, bool flat, bool boxClip,
                        const glm::mat4& model, float opacity) {
        if (m.empty()) return;
        mesh_.set("uModel", model);
        mesh_.set("uColor", glm::vec4(layer.color, 1.0f));
        mesh_.set("uColorMode", colorMode);
        mesh_.set("uOpacity", opacity);
        mesh_.set("uFlatShading", flat ? 1 : 0);
        mesh_.set("uBoxClip", boxClip ? 1 : 0);
        const bool transparent = opacity < 0.999f;
        glDepthMask(transparent ? GL_FALSE : GL_TRUE);
        m.draw();
        glDepthMask(GL_TRUE);
    };

    const Layer& surf = L[LayerId::Surface];
    const int surfMode = L.coloring() == SurfaceColoring::Lfs && L.hasLfs ? 2
                         : L.coloring() == SurfaceColoring::Uniform   ? 0
                                                                      : 1;
    struct Item {
        const GpuMesh* mesh;
        const Layer* layer;
        int mode;
        bool flat, box;
    };
    const Item items[] = {
        {&L.surface, &surf, surfMode, false, false},
        {&L.maInner, &L[LayerId::MaInner], 0, true, false},
        {&L.maOuter, &L[LayerId::MaOuter], 0, true, true},
        {&L.eps, &L[LayerId::Eps], 1, true, false},
    };
    // Opaque first, then transparent (without depth writes), in list order.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    for (int pass = 0; pass < 2; ++pass)
        for (const Item& it : items) {
            if (!it.layer->visible) continue;
            const bool transparent = it.layer->opacity < 0.999f;
            if (transparent != (pass == 1)) continue;
            drawMesh(*it.mesh, *it.layer, it.mode, it.flat, it.box, identity, it.layer->opacity);
        }
    glDisable(GL_POLYGON_OFFSET_FILL);

    // Lines and points.
    line_.use();
    line_.set("uModel", identity);
    line_.set("uView", view);
    line_.set("uProj", proj);
    line_.set("uClipPlane", plane);
    auto drawLines = [&](const GpuMesh& m, const Layer& layer, int colorMode, float pointSize, bool round,
                         float bias) {
        if (m.empty()) return;
        line_.set("uColor", glm::vec4(layer.color, 1.0f));
        line_.set("uColorMode", colorMode);
        line_.set("uOpacity", layer.opacity);
        line_.set("uPointSize", pointSize);
        line_.set("uRoundPoints", round ? 1 : 0);
        line_.set("uDepthBias", bias);
        m.draw();
    };
    if (L[LayerId::TessWire].visible) drawLines(L.tessWire, L[LayerId::TessWire], 0, 1.0f, false, 1e-3f);
    if (L[LayerId::Eps].visible) {
        Layer wire = L[LayerId::Eps];
        wire.color = glm::vec3(0.1f);
        wire.opacity = 0.5f;
        drawLines(L.epsWire, wire, 0, 1.0f, false, 1e-3f);
    }
    if (L[LayerId::Control].visible) drawLines(L.control, L[LayerId::Control], 0, 1.0f, false, 1e-3f);
    if (L[LayerId::Extraordinary].visible)
        drawLines(L.extraordinary, L[LayerId::Extraordinary], 1, s.pointSize, true, 2e-3f);

    // Picked medial spheres: markers always on top of the surface they sit on.
    const Layer& sph = L[LayerId::Spheres];
    if (sph.visible && L.pickInfo.valid) {
        if (L.pickInfo.hasSpheres) {
            mesh_.use();
            auto drawSphere = [&](const MedialSphere& m, const Layer& colorOf) {
                if (m.status == SphereStatus::Unbounded || !(m.radius > 0)) return;
                const glm::vec3 c(float(m.centre.x()), float(m.centre.y()), float(m.centre.z()));
                const glm::mat4 model = glm::scale(glm::translate(identity, c), glm::vec3(float(m.radius)));
                Layer l = colorOf;
                drawMesh(sphere_, l, 0, false, false, model, sph.opacity);
            };
            glEnable(GL_CULL_FACE);  // transparent spheres: back faces then front faces
            for (GLenum face : {GL_FRONT, GL_BACK}) {
                glCullFace(face);
                drawSphere(L.pickInfo.inner, L[LayerId::MaInner]);
                drawSphere(L.pickInfo.outer, L[LayerId::MaOuter]);
            }
            glDisable(GL_CULL_FACE);
            line_.use();
        }
        Layer marker = sph;
        marker.opacity = 1.0f;
        drawLines(L.pickLines, marker, 1, 1.0f, false, 1e-3f);
        drawLines(L.pickPoints, marker, 1, s.pointSize, true, 2e-3f);
    }
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace explorer
