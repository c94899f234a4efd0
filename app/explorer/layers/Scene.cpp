#include "layers/Scene.h"

#include "ComparisonSpec.h"
#include "RunParameters.h"

#include "medialoop/base/Errors.h"
#include "medialoop/mesh/MeshValidation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace explorer {

using namespace medialoop;

Scene::Scene() : layers_(createLayers()) {}
Scene::~Scene() = default;

Layer* Scene::find(const std::string& key) {
    for (auto& l : layers_)
        if (key == l->key()) return l.get();
    return nullptr;
}

const Layer* Scene::find(const std::string& key) const { return const_cast<Scene*>(this)->find(key); }

std::string Scene::knownLayerNames() {
    std::string s;
    for (const auto& l : createLayers()) {
        s += (s.empty() ? "" : ", ") + std::string(l->key());
        for (const std::string& a : l->aliases()) s += ", " + a;
    }
    return s;
}

void Scene::applyLayerList(const std::string& list) {
    for (auto& l : layers_) l->visible = false, l->opacity = l->listedOpacity;
    std::stringstream ss(list);
    std::string item;
    bool any = false;
    while (std::getline(ss, item, ',')) {
        if (item.empty()) continue;
        any = true;
        bool found = false;
        for (auto& l : layers_) {
            if (item == l->key()) l->visible = found = true;
            for (const std::string& a : l->aliases())
                if (item == a) {
                    l->visible = found = true;
                    l->applyAlias(item);
                }
        }
        if (!found) throw InputError("unknown layer '" + item + "' (known: " + knownLayerNames() + ")");
    }
    if (!any) throw InputError("--layers is empty");
}

bool Scene::playing() const {
    for (const auto& l : layers_)
        if (l->playing()) return true;
    return false;
}

void Scene::tick() {
    for (auto& l : layers_) l->tick();
}

bool Scene::wantsComparison() const {
    for (const auto& l : layers_)
        if (l->visible && l->wantsComparison()) return true;
    return false;
}

bool Scene::wantsSampling() const {
    for (const auto& l : layers_)
        if (l->visible && l->wantsSampling()) return true;
    return false;
}

int Scene::wantsMedialMesh() const {
    int want = -1;
    for (const auto& l : layers_)
        if (l->visible) want = std::max(want, l->wantsMedialMesh());
    return want;
}

void Scene::requestMedialMesh(PipelineParams& params) const {
    const int want = wantsMedialMesh();
    params.computeMedialMesh = params.computeMedialMesh || want >= 0;
    params.medialMeshSpheres = std::max(params.medialMeshSpheres, want);
}

bool Scene::wantsRates() const {
    for (const auto& l : layers_)
        if (l->visible && l->wantsRates()) return true;
    return false;
}

namespace {
// A comparison run goes with R when it is of the same mesh file, control points and display
// level, and differs only in what a ComparisonSpec may change (the worker may still be on an
// older run).
bool matches(const PipelineResult& r, const PipelineResult& c) {
    return isComparisonOf(r.params, c.params) && r.mesh && c.mesh && r.mesh->mesh.points == c.mesh->mesh.points;
}
}  // namespace

void Scene::copyChoicesFrom(const Scene& other) {
    for (std::size_t i = 0; i < layers_.size() && i < other.layers_.size(); ++i) {
        Layer& l = *layers_[i];
        const Layer& o = *other.layers_[i];
        l.visible = o.visible;
        l.color = o.color;
        l.opacity = o.opacity;
        l.copyChoices(o);
    }
}

void Scene::shareRangesFrom(const Scene& other) {
    for (std::size_t i = 0; i < layers_.size() && i < other.layers_.size(); ++i) layers_[i]->shareRanges(*other.layers_[i]);
}

std::vector<Legend> Scene::legends() const {
    std::vector<Legend> out;
    for (const auto& l : layers_)
        if (l->visible && l->available)
            for (Legend& g : l->legends()) out.push_back(std::move(g));
    return out;
}

void Scene::rebuild(std::shared_ptr<const PipelineResult> result, std::shared_ptr<const PipelineResult> comparison) {
    if (!result) return;
    result_ = std::move(result);
    rebuild(*result_, std::move(comparison));
}

void Scene::rebuild(const PipelineResult& r, std::shared_ptr<const PipelineResult> comparison) {
    const auto t0 = std::chrono::steady_clock::now();
    // Another control mesh clears the pick; the same one loaded again (another run of the same
    // file) keeps it.
    if (r.mesh != lastMesh_) {
        const bool same = r.mesh && lastMesh_ && r.mesh->mesh.points == lastMesh_->mesh.points &&
                          r.mesh->mesh.faces == lastMesh_->mesh.faces;
        if (!same) picked_ = -1, anchor_ = PickAnchor{};
    }
    lastMesh_ = r.mesh;
    if (r.foot && anchor_.valid() && (r.foot != lastFoot_ || picked_ < 0)) {
        // Another foot tessellation of the same surface (or the first after a snapshot without
        // one): the pick follows its surface position, not its vertex index.
        const TessellationLocator* loc = locator(r.foot, 1);
        picked_ = loc ? vertexAt(*r.foot, *loc, anchor_) : -1;
    }
    if (r.foot) lastFoot_ = r.foot;
    builtWith_ = comparison.get();
    comparison_ = comparison && matches(r, *comparison) ? std::move(comparison) : nullptr;
    for (auto& l : layers_) l->build(r, *this);
    glm::vec3 blo(std::numeric_limits<float>::max()), bhi(-std::numeric_limits<float>::max());
    bool any = false;
    for (const auto& l : layers_) {
        glm::vec3 a, b;
        if (!l->bounds(a, b)) continue;
        // A NaN or infinite corner (a corrupt overlay file) would leave the camera nowhere.
        if (!std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z)) continue;
        blo = glm::min(blo, a);
        bhi = glm::max(bhi, b);
        any = true;
    }
    hasGeometry = any;
    if (any) lo = blo, hi = bhi;
    if (picked_ >= 0 && (!r.foot || picked_ >= int(r.foot->vertices.size()))) picked_ = -1;
    // anchor_ stays: a run without foot points yet (the mesh stage) keeps the place for later.
    for (auto& l : layers_) l->picked(r, *this);
    rebuildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Scene::pick(const PipelineResult& r, int v) {
    picked_ = v >= 0 && r.foot && v < int(r.foot->vertices.size()) ? v : -1;
    anchor_ = picked_ >= 0 ? anchorOf(*r.foot, picked_) : PickAnchor{};
    if (r.foot) lastFoot_ = r.foot;
    for (auto& l : layers_) l->picked(r, *this);
}

const TessellationLocator* Scene::locator(const std::shared_ptr<const Tessellation>& t, int slot) const {
    CachedLocator& c = locators_[slot];
    if (!t) return nullptr;
    if (c.tessellation != t) {
        c.locator = std::make_unique<TessellationLocator>(*t);
        c.tessellation = t;
    }
    return c.locator.get();
}

std::optional<glm::vec3> Scene::raycast(const PipelineResult& r, const glm::vec3& o, const glm::vec3& d,
                                        const std::optional<glm::vec4>& keep) const {
    const TessellationLocator* loc = locator(r.display, 0);
    if (!loc || !(glm::length(d) > 0)) return std::nullopt;
    const glm::vec3 dir = glm::normalize(d);
    // Past a clipped-away hit by a small step (relative to the scene), so that the next cast
    // does not find the same triangle again; a ray crosses the surface a few times at most.
    const float step = 1e-5f * std::max(size(), 1e-6f);
    Vec3 origin(o.x, o.y, o.z);
    for (int crossings = 0; crossings < 256; ++crossings) {
        const auto hit = loc->raycast(origin, Vec3(dir.x, dir.y, dir.z));
        if (!hit) return std::nullopt;
        const glm::vec3 p = toGlm(hit->point);
        if (!keep || glm::dot(glm::vec3(*keep), p) + keep->w >= 0) return p;
        origin = hit->point + double(step) * Vec3(dir.x, dir.y, dir.z);
    }
    return std::nullopt;
}

int Scene::nearestFootVertex(const PipelineResult& r, const glm::vec3& p) const {
    const TessellationLocator* loc = locator(r.foot, 1);
    return loc ? loc->nearestVertex(Vec3(p.x, p.y, p.z)) : -1;
}

int Scene::exportObj(const std::string& prefix, const PipelineResult& r) const {
    int n = 0;
    for (const auto& l : layers_) n += l->exportObj(prefix, r);
    return n;
}

}  // namespace explorer
