#pragma once
// GPU meshes per layer, built from a PipelineResult: control mesh, limit surface (display
// tessellation), MA soups, eps-sampled mesh (hook), picked medial spheres.
#include "Gl.h"

#include "medialoop/pipeline/Pipeline.h"

#include <glm/glm.hpp>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace explorer {

struct Vertex {
    glm::vec3 pos{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec4 color{1.0f};
    float scalar = 0.0f;
};

class GpuMesh {
public:
    GpuMesh() = default;
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;
    void upload(const std::vector<Vertex>& vertices, GLenum mode);
    void clear();
    void draw() const;
    bool empty() const { return count_ == 0; }
    int count() const { return count_; }

private:
    GLuint vao_ = 0, vbo_ = 0;
    GLenum mode_ = GL_TRIANGLES;
    int count_ = 0;
};

enum class LayerId { Control, Extraordinary, Surface, TessWire, MaInner, MaOuter, Eps, Spheres, Count };
constexpr int kLayerCount = int(LayerId::Count);

struct Layer {
    const char* key;    // name on the command line (--layers)
    const char* label;  // name in the panel
    bool visible;
    glm::vec3 color;
    float opacity;
    bool available = false;  // has data
};

enum class SurfaceColoring { Uniform, Patches, Extraordinary, Lfs };

// What the medial-sphere readout shows for the picked foot point.
struct PickInfo {
    bool valid = false;
    int vertex = -1;  // foot-point tessellation vertex
    glm::vec3 foot{0.0f}, normal{0.0f};
    bool hasSpheres = false;
    medialoop::MedialSphere inner, outer;
    bool hasLfs = false;
    double lfs = 0;
};

class Layers {
public:
    Layers();
    std::array<Layer, kLayerCount> layers;
    Layer& operator[](LayerId id) { return layers[std::size_t(id)]; }
    const Layer& operator[](LayerId id) const { return layers[std::size_t(id)]; }

    // Applies a comma-separated --layers list: the named layers on, all others off.
    // "patches" and "lfs" switch the surface colouring. Throws InputError for unknown names.
    void applyLayerList(const std::string& list);

    // Rebuilds the GPU meshes whose inputs in R changed (the surface at DISPLAY_LEVEL).
    void rebuild(const medialoop::PipelineResult& r, int displayLevel);
    void setColoring(SurfaceColoring c);
    SurfaceColoring coloring() const { return coloring_; }
    // Picks foot-point vertex V of R->foot (or clears the pick if V < 0).
    void pick(const medialoop::PipelineResult& r, int v);
    // Nearest foot-point vertex to P, -1 if there is no foot tessellation.
    int nearestFootVertex(const medialoop::PipelineResult& r, const glm::vec3& p) const;

    // Ray cast against the display tessellation; true and the hit point if it hits.
    bool raycast(const glm::vec3& origin, const glm::vec3& dir, glm::vec3& hit) const;

    // Scene box (limit-surface display tessellation, or the control mesh).
    glm::vec3 lo{-1.0f}, hi{1.0f};
    bool hasGeometry = false;
    int displayLevel = 0;

    // lfs colour map range: data range and the user's range.
    float lfsDataMin = 0, lfsDataMax = 1, lfsMin = 0, lfsMax = 1;
    bool lfsLog = false;
    bool hasLfs = false;

    PickInfo pickInfo;
    bool surfaceWireOverlay = false;

    // GPU meshes.
    GpuMesh control, extraordinary, surface, tessWire, maInner, maOuter, eps, epsWire;
    int epsSamples = 0, epsTriangles = 0, epsMaxDepth = 0;
    GpuMesh pickPoints, pickLines;
    float maScale = 1.0f;  // size of the scene, for unbounded-sphere lines

    // Statistics for the panel.
    int displayTriangles = 0;
    int innerTriangles = 0, outerTriangles = 0, innerDropped = 0, outerDropped = 0;
    std::array<int, 4> innerStatus{}, outerStatus{};
    double rebuildSeconds = 0;

    std::vector<Vertex> surfaceVertices() const { return surfaceCpu_; }
    const medialoop::Tessellation* displayTessellation() const { return display_.get(); }
    const std::vector<float>& displayLfs() const { return displayLfsPerVertex_; }

private:
    void uploadSurfaceColors();
    SurfaceColoring coloring_ = SurfaceColoring::Uniform;
    const void *lastMesh_ = nullptr, *lastSurface_ = nullptr, *lastLfs_ = nullptr, *lastAxis_ = nullptr,
               *lastEps_ = nullptr;
    std::unique_ptr<medialoop::Tessellation> display_;
    std::vector<Vertex> surfaceCpu_;
    std::vector<int> surfaceTriPatch_;
    std::vector<glm::vec3> surfaceUvw_;  // barycentric (1-u-v, u, v) of each soup vertex in its patch
    std::vector<float> displayLfsPerVertex_;
    std::vector<int> surfaceGlobalVertex_;
    std::vector<bool> patchTouches_;
    std::vector<std::array<bool, 3>> patchCornerEv_;
    std::vector<std::array<glm::vec3, 3>> patchCornerColor_;
};

}  // namespace explorer
