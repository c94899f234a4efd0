#pragma once
// The explorer's one vertex format and its GL buffer: a VAO + VBO drawn with glDrawArrays.
// Layers fill std::vector<Vertex> on the CPU and upload it; nothing here knows about layers.
#include "Gl.h"

#include "medialoop/base/TriMesh.h"

#include <glm/glm.hpp>
#include <vector>

namespace explorer {

// Attribute locations 0..3 of shaders/mesh.vert and shaders/line.vert.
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
    // Needs a current context (creates the VAO/VBO on first use).
    void upload(const std::vector<Vertex>& vertices, GLenum mode);
    void clear();
    void draw() const;
    bool empty() const { return count_ == 0; }

private:
    GLuint vao_ = 0, vbo_ = 0;
    GLenum mode_ = GL_TRIANGLES;
    int count_ = 0;
};

// Balls drawn as impostors (shaders/ball.*): one instanced view-facing quad per ball, the
// sphere ray-cast per fragment. Keeps a CPU copy, so that the renderer can draw them front to
// back (opaque balls: the depth test then rejects the hidden ones' fragments early).
struct GpuSphere {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
    glm::vec4 color{1.0f};
};

class GpuSpheres {
public:
    GpuSpheres() = default;
    ~GpuSpheres();
    GpuSpheres(const GpuSpheres&) = delete;
    GpuSpheres& operator=(const GpuSpheres&) = delete;
    void upload(std::vector<GpuSphere> spheres);  // needs a current context
    void clear();
    // Draws them all, nearest centre first under VIEW (re-uploaded only when the order changes).
    void draw(const glm::mat4& view) const;
    bool empty() const { return spheres_.empty(); }
    std::size_t size() const { return spheres_.size(); }

private:
    GLuint vao_ = 0, quad_ = 0, instances_ = 0;
    std::vector<GpuSphere> spheres_;
    mutable std::vector<int> order_;
    mutable glm::vec3 orderedFor_{0.0f};  // the view direction the buffer is sorted along
    mutable bool ordered_ = false;
};

// The unit sphere as an icosphere of LEVEL subdivisions, unrolled into triangles with radial
// normals: the mesh the sphere-drawing layers scale and place with MeshStyle::model.
std::vector<Vertex> unitSphereTriangles(int level);

inline glm::vec3 toGlm(const medialoop::Vec3& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); }

}  // namespace explorer
