#include "GpuMesh.h"

#include <algorithm>
#include <cstddef>
#include <numeric>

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

GpuSpheres::~GpuSpheres() { clear(); }

void GpuSpheres::clear() {
    if (glAlive()) {
        if (quad_) glDeleteBuffers(1, &quad_);
        if (instances_) glDeleteBuffers(1, &instances_);
        if (vao_) glDeleteVertexArrays(1, &vao_);
    }
    vao_ = quad_ = instances_ = 0;
    spheres_.clear();
    ordered_ = false;
}

void GpuSpheres::upload(std::vector<GpuSphere> spheres) {
    if (!vao_) {
        glGenVertexArrays(1, &vao_);
        glGenBuffers(1, &quad_);
        glGenBuffers(1, &instances_);
        glBindVertexArray(vao_);
        const float corners[8] = {-1.0f, -1.0f, 1.0f, -1.0f, -1.0f, 1.0f, 1.0f, 1.0f};  // a strip
        glBindBuffer(GL_ARRAY_BUFFER, quad_);
        glBufferData(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
        glBindBuffer(GL_ARRAY_BUFFER, instances_);
        const auto stride = GLsizei(sizeof(GpuSphere));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GpuSphere, centre)));
        glVertexAttribDivisor(1, 1);
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GpuSphere, color)));
        glVertexAttribDivisor(2, 1);
        glBindVertexArray(0);
    }
    spheres_ = std::move(spheres);
    glBindBuffer(GL_ARRAY_BUFFER, instances_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(spheres_.size() * sizeof(GpuSphere)), spheres_.empty() ? nullptr : spheres_.data(),
                 GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    ordered_ = false;
}

void GpuSpheres::draw(const glm::mat4& view) const {
    if (spheres_.empty()) return;
    // Front to back along the view direction (the view's third row): with opaque balls the
    // nearer ones fill the depth buffer first. The order depends on the direction only (a
    // translation adds the same to every depth), so it is sorted again only when that turns.
    const glm::vec3 axis(view[0][2], view[1][2], view[2][2]);
    if (!ordered_ || axis != orderedFor_) {
        order_.resize(spheres_.size());
        std::iota(order_.begin(), order_.end(), 0);
        std::vector<float> depth(spheres_.size());
        for (std::size_t i = 0; i < spheres_.size(); ++i) depth[i] = glm::dot(axis, spheres_[i].centre);
        // View space looks down -z: the largest z is nearest. Ties by index (deterministic).
        std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return depth[std::size_t(a)] > depth[std::size_t(b)]; });
        std::vector<GpuSphere> sorted(spheres_.size());
        for (std::size_t i = 0; i < order_.size(); ++i) sorted[i] = spheres_[std::size_t(order_[i])];
        glBindBuffer(GL_ARRAY_BUFFER, instances_);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(sorted.size() * sizeof(GpuSphere)), sorted.data());
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        orderedFor_ = axis;
        ordered_ = true;
    }
    glBindVertexArray(vao_);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(spheres_.size()));
    glBindVertexArray(0);
}

}  // namespace explorer
