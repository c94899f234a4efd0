#include "Layers.h"

#include "Colormap.h"

#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/base/Errors.h"
#include "medialoop/medial/MedialAxis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace explorer {

using namespace medialoop;

namespace {

glm::vec3 toGlm(const Vec3& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); }

}  // namespace

// ---------------------------------------------------------------------------------------
GpuMesh::~GpuMesh() { clear(); }

void GpuMesh::clear() {
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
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

// ---------------------------------------------------------------------------------------
Layers::Layers()
    : layers{{
          {"control", "Control mesh (wire)", true, {0.15f, 0.15f, 0.18f}, 1.0f},
          {"extraordinary", "Extraordinary vertices", true, {1.0f, 0.5f, 0.1f}, 1.0f},
          {"surface", "Limit surface", true, {0.72f, 0.76f, 0.82f}, 1.0f},
          {"tess-wire", "Tessellation wireframe", false, {0.25f, 0.25f, 0.3f}, 0.6f},
          {"ma-inner", "Inner medial axis", false, {0.86f, 0.22f, 0.18f}, 1.0f},
          {"ma-outer", "Outer medial axis", false, {0.18f, 0.42f, 0.92f}, 1.0f},
          {"eps", "eps-sampled mesh (depth)", false, {0.9f, 0.9f, 0.9f}, 1.0f},
          {"spheres", "Medial spheres (pick)", true, {1.0f, 1.0f, 1.0f}, 0.35f},
      }} {}

void Layers::applyLayerList(const std::string& list) {
    for (auto& l : layers) l.visible = false;
    std::stringstream ss(list);
    std::string item;
    bool any = false;
    while (std::getline(ss, item, ',')) {
        if (item.empty()) continue;
        any = true;
        if (item == "patches") {
            (*this)[LayerId::Surface].visible = true;
            coloring_ = SurfaceColoring::Patches;
            continue;
        }
        if (item == "ev-patches") {
            (*this)[LayerId::Surface].visible = true;
            coloring_ = SurfaceColoring::Extraordinary;
            continue;
        }
        if (item == "lfs") {
            (*this)[LayerId::Surface].visible = true;
            coloring_ = SurfaceColoring::Lfs;
            continue;
        }
        bool found = false;
        for (auto& l : layers)
            if (item == l.key) l.visible = found = true;
        if (!found)
            throw InputError("unknown layer '" + item +
                             "' (known: control, extraordinary, surface, patches, ev-patches, lfs, tess-wire, "
                             "ma-inner, ma-outer, eps, spheres)");
    }
    if (!any) throw InputError("--layers is empty");
}

void Layers::rebuild(const PipelineResult& r, int level) {
    const auto t0 = std::chrono::steady_clock::now();
    // Only the parts whose inputs changed are rebuilt (each pipeline stage publishes a new
    // snapshot that shares the earlier stages' objects).
    const bool geomChanged = r.mesh.get() != lastMesh_ || r.surface.get() != lastSurface_ || level != displayLevel;
    const bool lfsChanged = geomChanged || r.lfs.get() != lastLfs_;
    const bool axisChanged = r.axis.get() != lastAxis_;
    const bool epsChanged = r.eps.get() != lastEps_;
    lastMesh_ = r.mesh.get();
    lastSurface_ = r.surface.get();
    lastLfs_ = r.lfs.get();
    lastAxis_ = r.axis.get();
    lastEps_ = r.eps.get();
    displayLevel = level;
    if (geomChanged) {
        hasGeometry = false;
        for (LayerId id : {LayerId::Control, LayerId::Extraordinary, LayerId::Surface, LayerId::TessWire})
            (*this)[id].available = false;
        control.clear();
        extraordinary.clear();
        surface.clear();
        tessWire.clear();
        display_.reset();
        surfaceCpu_.clear();
        displayTriangles = 0;
    }
    if (lfsChanged) {
        displayLfsPerVertex_.clear();
        hasLfs = false;
    }
    if (axisChanged) {
        (*this)[LayerId::MaInner].available = (*this)[LayerId::MaOuter].available = false;
        maInner.clear();
        maOuter.clear();
        innerTriangles = outerTriangles = innerDropped = outerDropped = 0;
    }
    if (epsChanged) {
        (*this)[LayerId::Eps].available = false;
        eps.clear();
        epsWire.clear();
        epsSamples = epsTriangles = epsMaxDepth = 0;
    }
    innerStatus.fill(0);
    outerStatus.fill(0);
    (*this)[LayerId::Spheres].available = false;

    // Control mesh wireframe and extraordinary vertices.
    if (geomChanged && r.mesh) {
        const TriMesh& m = r.mesh->mesh;
        std::vector<int> valence(m.points.size(), 0);
        std::vector<Vertex> lines;
        lines.reserve(m.faces.size() * 6);
        glm::vec3 blo(std::numeric_limits<float>::max()), bhi(-std::numeric_limits<float>::max());
        for (const auto& p : m.points) {
            blo = glm::min(blo, toGlm(p));
            bhi = glm::max(bhi, toGlm(p));
        }
        for (const Tri& f : m.faces)
            for (int i = 0; i < 3; ++i) {
                const int a = f[i], b = f[(i + 1) % 3];
                ++valence[a];  // each vertex of a closed manifold: valence = incident faces
                if (a < b) {  // each edge of a closed manifold appears once as (a, b), a < b
                    Vertex va, vb;
                    va.pos = toGlm(m.points[a]);
                    vb.pos = toGlm(m.points[b]);
                    lines.push_back(va);
                    lines.push_back(vb);
                }
            }
        control.upload(lines, GL_LINES);
        std::vector<Vertex> pts;
        for (std::size_t i = 0; i < m.points.size(); ++i)
            if (valence[i] != 6) {
                Vertex v;
                v.pos = toGlm(m.points[i]);
                v.color = glm::vec4(valenceColor(valence[i]), 1.0f);
                pts.push_back(v);
            }
        extraordinary.upload(pts, GL_POINTS);
        (*this)[LayerId::Control].available = true;
        (*this)[LayerId::Extraordinary].available = !pts.empty();
        lo = blo;
        hi = bhi;
        hasGeometry = true;
    }

    // Limit surface at the display level.
    if (geomChanged && r.surface) {
        // The worker tessellates at the display level already; only a level changed in the
        // panel since the run is tessellated here.
        display_ = r.display && r.display->level == level ? std::make_unique<Tessellation>(*r.display)
                                                           : std::make_unique<Tessellation>(tessellate(*r.surface, level));
        const Tessellation& t = *display_;
        glm::vec3 blo(std::numeric_limits<float>::max()), bhi(-std::numeric_limits<float>::max());
        for (const auto& s : t.vertices) {
            blo = glm::min(blo, toGlm(s.geom.p));
            bhi = glm::max(bhi, toGlm(s.geom.p));
        }
        lo = glm::min(lo, blo);
        hi = glm::max(hi, bhi);
        const std::vector<Vec3> normals = t.normals();
        const int np = r.surface->numPatches();
        patchTouches_.assign(std::size_t(np), false);
        patchCornerEv_.assign(std::size_t(np), {false, false, false});
        patchCornerColor_.assign(std::size_t(np), {});
        for (int k = 0; k < np; ++k) {
            const PatchInfo& info = r.surface->patch(k);
            patchTouches_[std::size_t(k)] = info.touchesExtraordinary();
            for (int j = 0; j < 3; ++j) {
                patchCornerEv_[std::size_t(k)][std::size_t(j)] = info.cornerExtraordinary[std::size_t(j)];
                patchCornerColor_[std::size_t(k)][std::size_t(j)] = valenceColor(info.cornerValence[std::size_t(j)]);
            }
        }
        // Per-patch local index of each global vertex, for the (u, v) in the triangle's own patch.
        std::vector<std::unordered_map<int, int>> local(t.patchVertexIds.size());
        for (std::size_t k = 0; k < t.patchVertexIds.size(); ++k)
            for (std::size_t j = 0; j < t.patchVertexIds[k].size(); ++j) local[k][t.patchVertexIds[k][j]] = int(j);
        surfaceCpu_.resize(t.triangles.size() * 3);
        surfaceUvw_.resize(t.triangles.size() * 3);
        surfaceTriPatch_.resize(t.triangles.size());
        surfaceGlobalVertex_.resize(t.triangles.size() * 3);
        std::vector<Vertex> wire;
        wire.reserve(t.triangles.size() * 6);
        for (std::size_t ti = 0; ti < t.triangles.size(); ++ti) {
            const int k = ti < t.trianglePatch.size() ? t.trianglePatch[ti] : 0;
            surfaceTriPatch_[ti] = k;
            for (int c = 0; c < 3; ++c) {
                const int g = t.triangles[ti][c];
                Vertex& v = surfaceCpu_[ti * 3 + c];
                v.pos = toGlm(t.vertices[g].geom.p);
                v.normal = toGlm(normals[g]);
                surfaceGlobalVertex_[ti * 3 + c] = g;
                glm::vec3 uvw(1.0f / 3.0f);
                if (std::size_t(k) < local.size()) {
                    auto it = local[k].find(g);
                    if (it != local[k].end()) {
                        const Vec2& uv = t.patchUV[k][it->second];
                        uvw = glm::vec3(float(1 - uv.x() - uv.y()), float(uv.x()), float(uv.y()));
                    }
                }
                surfaceUvw_[ti * 3 + c] = uvw;
                Vertex a, b;
                a.pos = v.pos;
                b.pos = toGlm(t.vertices[t.triangles[ti][(c + 1) % 3]].geom.p);
                wire.push_back(a);
                wire.push_back(b);
            }
        }
        tessWire.upload(wire, GL_LINES);
        displayTriangles = int(t.triangles.size());
        (*this)[LayerId::Surface].available = true;
        (*this)[LayerId::TessWire].available = true;
        hasGeometry = true;

    }
        const bool ready = r.displayLfs && r.display && r.display->level == level;
        const bool workerWillProvide = !ready && !r.finished && r.params.displayLevel == level;
        if (lfsChanged && r.lfs && display_ && workerWillProvide) lastLfs_ = nullptr;  // next snapshot has it
        if (lfsChanged && r.lfs && display_ && !workerWillProvide) {
            const Tessellation& t = *display_;
            std::vector<Vec3> qs;
            qs.reserve(t.vertices.size());
            for (const auto& s : t.vertices) qs.push_back(s.geom.p);
            const std::vector<double> l = ready ? *r.displayLfs : r.lfs->lfs(qs);
            displayLfsPerVertex_.assign(l.begin(), l.end());
            std::vector<float> sorted;
            for (float x : displayLfsPerVertex_)
                if (std::isfinite(x) && x > 0) sorted.push_back(x);
            if (!sorted.empty()) {
                std::sort(sorted.begin(), sorted.end());
                lfsDataMin = sorted.front();
                lfsDataMax = sorted.back();
                if (lfsDataMax <= lfsDataMin) lfsDataMax = lfsDataMin * 1.001f + 1e-9f;
                lfsMin = lfsDataMin;
                lfsMax = lfsDataMax;
                hasLfs = true;
            }
        }
    if (lfsChanged) uploadSurfaceColors();
    maScale = glm::length(hi - lo);

    // Medial axis soups.
    auto soup = [&](const MedialSoup& s, GpuMesh& mesh, int& count, int& dropped) {
        std::vector<Vertex> v;
        v.reserve(s.triangles.size() * 3);
        for (const Tri& t : s.triangles) {
            const glm::vec3 a = toGlm(s.points[t[0]]), b = toGlm(s.points[t[1]]), c = toGlm(s.points[t[2]]);
            glm::vec3 n = glm::cross(b - a, c - a);
            const float len = glm::length(n);
            n = len > 0 ? n / len : glm::vec3(0, 0, 1);
            for (const glm::vec3& p : {a, b, c}) {
                Vertex x;
                x.pos = p;
                x.normal = n;
                v.push_back(x);
            }
        }
        mesh.upload(v, GL_TRIANGLES);
        count = int(s.triangles.size());
        dropped = s.droppedTriangles;
    };
    if (axisChanged && r.axis) {
        soup(r.axis->inner, maInner, innerTriangles, innerDropped);
        soup(r.axis->outer, maOuter, outerTriangles, outerDropped);
        (*this)[LayerId::MaInner].available = innerTriangles > 0;
        (*this)[LayerId::MaOuter].available = outerTriangles > 0;
    }
    if (r.spheres) {
        for (const auto& s : r.spheres->inner) ++innerStatus[std::min<std::size_t>(std::size_t(s.status), 3)];
        for (const auto& s : r.spheres->outer) ++outerStatus[std::min<std::size_t>(std::size_t(s.status), 3)];
        (*this)[LayerId::Spheres].available = r.foot != nullptr;
    }

    // eps-sampled mesh: flat triangles coloured by the recursion depth of their deepest
    // corner (depth 0 = control vertex), plus its edges.
    if (epsChanged && r.eps) {
        const EpsSampling& e = *r.eps;
        std::vector<Vertex> v, wire;
        v.reserve(e.triangles.size() * 3);
        wire.reserve(e.triangles.size() * 6);
        epsMaxDepth = 0;
        for (const auto& s : e.samples) epsMaxDepth = std::max(epsMaxDepth, s.depth);
        for (const Tri& t : e.triangles) {
            int d = 0;
            for (int c = 0; c < 3; ++c) d = std::max(d, e.samples[std::size_t(t[std::size_t(c)])].depth);
            const glm::vec4 col(depthColor(d, epsMaxDepth), 1.0f);
            for (int c = 0; c < 3; ++c) {
                Vertex x;
                x.pos = toGlm(e.samples[std::size_t(t[std::size_t(c)])].p);
                x.color = col;
                x.scalar = float(d);
                v.push_back(x);
                Vertex a, b;
                a.pos = x.pos;
                b.pos = toGlm(e.samples[std::size_t(t[std::size_t((c + 1) % 3)])].p);
                wire.push_back(a);
                wire.push_back(b);
            }
        }
        eps.upload(v, GL_TRIANGLES);
        epsWire.upload(wire, GL_LINES);
        epsSamples = int(e.samples.size());
        epsTriangles = int(e.triangles.size());
        (*this)[LayerId::Eps].available = epsTriangles > 0;
    }

    if (pickInfo.vertex >= 0) pick(r, pickInfo.vertex);
    rebuildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Layers::setColoring(SurfaceColoring c) {
    coloring_ = c;
    uploadSurfaceColors();
}

void Layers::uploadSurfaceColors() {
    if (surfaceCpu_.empty()) return;
    const glm::vec3 base = (*this)[LayerId::Surface].color;
    for (std::size_t i = 0; i < surfaceCpu_.size(); ++i) {
        Vertex& v = surfaceCpu_[i];
        const int k = surfaceTriPatch_[i / 3];
        switch (coloring_) {
            case SurfaceColoring::Uniform: v.color = glm::vec4(base, 1.0f); break;
            case SurfaceColoring::Patches: v.color = glm::vec4(categorical(k), 1.0f); break;
            case SurfaceColoring::Extraordinary: {
                glm::vec3 c = base * 0.85f;
                if (k < int(patchTouches_.size()) && patchTouches_[std::size_t(k)]) {
                    c = glm::vec3(0.95f, 0.78f, 0.45f);
                    const glm::vec3 w = surfaceUvw_[i];
                    for (int j = 0; j < 3; ++j)
                        if (patchCornerEv_[std::size_t(k)][std::size_t(j)]) {
                            const float a = std::pow(std::clamp(w[j], 0.0f, 1.0f), 2.0f);
                            c = glm::mix(c, patchCornerColor_[std::size_t(k)][std::size_t(j)], a);
                        }
                }
                v.color = glm::vec4(c, 1.0f);
                break;
            }
            case SurfaceColoring::Lfs: v.color = glm::vec4(base, 1.0f); break;
        }
        const int g = surfaceGlobalVertex_[i];
        v.scalar = g < int(displayLfsPerVertex_.size()) ? displayLfsPerVertex_[g] : 0.0f;
    }
    surface.upload(surfaceCpu_, GL_TRIANGLES);
}

int Layers::nearestFootVertex(const PipelineResult& r, const glm::vec3& p) const {
    if (!r.foot) return -1;
    int best = -1;
    double bd = std::numeric_limits<double>::max();
    const Vec3 q(p.x, p.y, p.z);
    for (std::size_t i = 0; i < r.foot->vertices.size(); ++i) {
        const double d = (r.foot->vertices[i].geom.p - q).squaredNorm();
        if (d < bd) {
            bd = d;
            best = int(i);
        }
    }
    return best;
}

void Layers::pick(const PipelineResult& r, int v) {
    pickInfo = PickInfo{};
    pickPoints.clear();
    pickLines.clear();
    if (v < 0 || !r.foot || v >= int(r.foot->vertices.size())) return;
    pickInfo.valid = true;
    pickInfo.vertex = v;
    const SurfaceSample& s = r.foot->vertices[std::size_t(v)];
    pickInfo.foot = toGlm(s.geom.p);
    pickInfo.normal = toGlm(s.geom.normal());
    std::vector<Vertex> pts, lines;
    auto point = [&](const glm::vec3& p, const glm::vec3& c) {
        Vertex x;
        x.pos = p;
        x.color = glm::vec4(c, 1.0f);
        pts.push_back(x);
    };
    auto line = [&](const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
        Vertex x, y;
        x.pos = a;
        y.pos = b;
        x.color = y.color = glm::vec4(c, 1.0f);
        lines.push_back(x);
        lines.push_back(y);
    };
    point(pickInfo.foot, glm::vec3(1.0f, 1.0f, 0.2f));
    const glm::vec3 ci = (*this)[LayerId::MaInner].color, co = (*this)[LayerId::MaOuter].color;
    glm::vec3 innerEnd = pickInfo.foot - 0.25f * maScale * pickInfo.normal;
    glm::vec3 outerEnd = pickInfo.foot + 0.25f * maScale * pickInfo.normal;
    if (r.spheres && std::size_t(v) < r.spheres->inner.size() && std::size_t(v) < r.spheres->outer.size()) {
        pickInfo.hasSpheres = true;
        pickInfo.inner = r.spheres->inner[std::size_t(v)];
        pickInfo.outer = r.spheres->outer[std::size_t(v)];
        innerEnd = toGlm(pickInfo.inner.centre);
        point(innerEnd, ci);
        if (pickInfo.inner.touchPatch >= 0) point(toGlm(pickInfo.inner.touch), glm::mix(ci, glm::vec3(1), 0.4f));
        if (pickInfo.outer.status != SphereStatus::Unbounded) {
            outerEnd = toGlm(pickInfo.outer.centre);
            point(outerEnd, co);
            if (pickInfo.outer.touchPatch >= 0) point(toGlm(pickInfo.outer.touch), glm::mix(co, glm::vec3(1), 0.4f));
        }
    }
    line(pickInfo.foot, innerEnd, ci);
    line(pickInfo.foot, outerEnd, co);
    if (r.lfs) {
        pickInfo.hasLfs = true;
        pickInfo.lfs = r.lfs->lfs(s.geom.p);
    }
    pickPoints.upload(pts, GL_POINTS);
    pickLines.upload(lines, GL_LINES);
}

bool Layers::raycast(const glm::vec3& o, const glm::vec3& d, glm::vec3& hit) const {
    float best = std::numeric_limits<float>::max();
    bool found = false;
    for (std::size_t i = 0; i + 2 < surfaceCpu_.size(); i += 3) {
        const glm::vec3 a = surfaceCpu_[i].pos, b = surfaceCpu_[i + 1].pos, c = surfaceCpu_[i + 2].pos;
        // Möller-Trumbore
        const glm::vec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
        const float det = glm::dot(e1, p);
        if (std::fabs(det) < 1e-12f) continue;
        const float inv = 1.0f / det;
        const glm::vec3 s = o - a;
        const float u = glm::dot(s, p) * inv;
        if (u < 0 || u > 1) continue;
        const glm::vec3 q = glm::cross(s, e1);
        const float v = glm::dot(d, q) * inv;
        if (v < 0 || u + v > 1) continue;
        const float t = glm::dot(e2, q) * inv;
        if (t > 0 && t < best) {
            best = t;
            found = true;
        }
    }
    if (found) hit = o + best * d;
    return found;
}

}  // namespace explorer
