#include "GpuMesh.h"

#include <cstddef>

#include "medialoop/mesh/ShapeGenerators.h"

namespace explorer {

std::vector<Vertex> unitSphereTriangles(int level) {
    const medialoop::TriMesh ico = medialoop::makeIcosphere(level);
    std::vector<Vertex> v;
    v.reserve(ico.faces.size() * 3);
    for (const medialoop::Tri& t : ico.faces)
        for (std::size_t c = 0; c < 3; ++c) {
            Vertex x;
            x.pos = glm::normalize(toGlm(ico.points[std::size_t(t[c])]));
            x.normal = x.pos;
            v.push_back(x);
        }
    return v;
}

GpuMesh::~GpuMesh() { clear(); }

void GpuMesh::clear() {
    if (glAlive()) {
        if (vbo_) glDeleteBuffers(1, &vbo_);
        if (vao_) glDeleteVertexArrays(1, &vao_);
    }
    vbo_ = vao_ = 0;
    count_ = 0;
}

void GpuMesh::upload(const std::vector<Vertex>& v, GLenum mode) {
    if (!vao_) {
        glGenVertexArrays(1, &vao_);
        glGenBuffers(1, &vbo_);
        glBindVertexArray(vao_);
        glBindBuffer(GL_ARRAY_BUFFER, vbo_);
        const auto stride = GLsizei(sizeof(Vertex));
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, pos)));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, normal)));
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, color)));
        glEnableVertexAttribArray(3);
        glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, scalar)));
    }
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(Vertex)), v.empty() ? nullptr : v.data(),
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
    mode_ = mode;
    count_ = int(v.size());
}

void GpuMesh::draw() const {
    if (!count_) return;
    glBindVertexArray(vao_);
    glDrawArrays(mode_, 0, count_);
    glBindVertexArray(0);
}

}  // namespace explorer
