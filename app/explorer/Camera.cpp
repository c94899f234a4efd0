#include "Camera.h"
#include "UntrustedJson.h"

#include "medialoop/base/Errors.h"
#include "medialoop/mesh/MeshIO.h"

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace explorer {

namespace {
constexpr float kMaxPitch = 1.55f;
}

void Camera::frame(const glm::vec3& lo, const glm::vec3& hi) {
    target = 0.5f * (lo + hi);
    sceneRadius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
    distance = sceneRadius / std::sin(glm::radians(fovDeg) * 0.5f) * 1.05f;
    homeTarget = target;
    homeDistance = distance;
    homeYaw = yaw;
    homePitch = pitch;
}

void Camera::reset() {
    target = homeTarget;
    distance = homeDistance;
    yaw = homeYaw;
    pitch = homePitch;
}

void Camera::orbit(float dYaw, float dPitch) {
    yaw += dYaw;
    pitch = std::clamp(pitch + dPitch, -kMaxPitch, kMaxPitch);
}

void Camera::pan(float dx, float dy, float viewportH) {
    const glm::vec3 f = glm::normalize(target - eye());
    const glm::vec3 r = glm::normalize(glm::cross(f, upVector()));
    const glm::vec3 u = glm::cross(r, f);
    const float worldPerPixel = 2.0f * distance * std::tan(glm::radians(fovDeg) * 0.5f) / std::max(viewportH, 1.0f);
    target += (-dx * r + dy * u) * worldPerPixel;
}

void Camera::zoom(float steps) { distance = std::max(distance * std::pow(0.9f, steps), 1e-4f * sceneRadius); }

void Camera::lookFrom(const glm::vec3& dir) {
    const float n = glm::length(dir);
    if (!(n > 0)) return;
    const glm::vec3 d = dir / n;
    glm::vec3 a(0.0f), b(0.0f);  // the frame of eye()
    a[(up + 1) % 3] = 1.0f;
    b[(up + 2) % 3] = 1.0f;
    pitch = std::clamp(std::asin(std::clamp(d[up], -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
    const float x = glm::dot(d, a), y = glm::dot(d, b);
    if (x * x + y * y > 1e-12f) yaw = std::atan2(y, x);
}

glm::vec3 Camera::upVector() const {
    glm::vec3 u(0.0f);
    u[up] = 1.0f;
    return u;
}

glm::vec3 Camera::eye() const {
    // (a, b, up) a right-handed frame: yaw turns from a towards b, as from x towards y for z-up.
    glm::vec3 a(0.0f), b(0.0f);
    a[(up + 1) % 3] = 1.0f;
    b[(up + 2) % 3] = 1.0f;
    const glm::vec3 dir = std::cos(pitch) * (std::cos(yaw) * a + std::sin(yaw) * b) + std::sin(pitch) * upVector();
    return target + distance * dir;
}

glm::mat4 Camera::view() const { return glm::lookAt(eye(), target, upVector()); }

int Camera::parseUp(const std::string& name) {
    if (name == "x") return 0;
    if (name == "y") return 1;
    if (name == "z") return 2;
    throw medialoop::InputError("up axis must be x, y or z, not '" + name + "'");
}

glm::mat4 Camera::projection(float aspect) const {
    const float nearP = std::max(distance - 3.0f * sceneRadius, distance * 1e-2f);
    const float farP = distance + 4.0f * sceneRadius;
    return glm::perspective(glm::radians(fovDeg), aspect, nearP, farP);
}

void Camera::ray(float px, float py, int w, int h, glm::vec3& origin, glm::vec3& dir) const {
    const glm::mat4 inv = glm::inverse(projection(float(w) / float(std::max(h, 1))) * view());
    const float x = 2.0f * (px + 0.5f) / float(w) - 1.0f;
    const float y = 1.0f - 2.0f * (py + 0.5f) / float(h);
    glm::vec4 a = inv * glm::vec4(x, y, -1.0f, 1.0f);
    glm::vec4 b = inv * glm::vec4(x, y, 1.0f, 1.0f);
    a /= a.w;
    b /= b.w;
    origin = glm::vec3(a);
    dir = glm::normalize(glm::vec3(b - a));
}

std::string Camera::toJson() const {
    nlohmann::json j;
    j["target"] = {target.x, target.y, target.z};
    j["distance"] = distance;
    j["yaw"] = yaw;
    j["pitch"] = pitch;
    j["fov_deg"] = fovDeg;
    j["up"] = std::string(1, "xyz"[up]);
    j["scene_radius"] = sceneRadius;
    return j.dump(2) + "\n";
}

void Camera::fromJson(const std::string& text) {
    const nlohmann::json j = medialoop::cli::parseUntrustedJson(text, "camera");
    const auto& t = j.at("target");
    target = glm::vec3(t.at(0).get<float>(), t.at(1).get<float>(), t.at(2).get<float>());
    distance = j.at("distance").get<float>();
    yaw = j.at("yaw").get<float>();
    pitch = j.at("pitch").get<float>();
    fovDeg = j.value("fov_deg", fovDeg);
    sceneRadius = j.value("scene_radius", sceneRadius);
    if (j.contains("up")) up = parseUp(j.at("up").get<std::string>());
    if (!(distance > 0) || !(fovDeg > 1 && fovDeg < 179) || !(sceneRadius > 0))
        throw std::runtime_error("distance, fov_deg and scene_radius must be positive");
    // A float view of a scene of any size: beyond these the image is blank (a 1e39 target is
    // inf, a 1e-44 distance denormal), so such a camera is refused, not rendered.
    const float far = 1e6f * sceneRadius, near = 1e-6f * sceneRadius;
    if (!std::isfinite(target.x) || !std::isfinite(target.y) || !std::isfinite(target.z) ||
        std::max({std::abs(target.x), std::abs(target.y), std::abs(target.z)}) > far || !(distance <= far) ||
        !(distance >= near) || !(std::abs(yaw) <= 1e6f) || !(std::abs(pitch) <= 1e6f) || !(sceneRadius < 1e30f))
        throw std::runtime_error("camera out of range: target within 1e6 scene radii, distance in [1e-6, 1e6] scene "
                                 "radii, |yaw|, |pitch| <= 1e6 degrees");
    homeTarget = target;
    homeDistance = distance;
    homeYaw = yaw;
    homePitch = pitch;
}

void Camera::save(const std::string& path) const { medialoop::writeTextFile(path, toJson()); }

void Camera::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw medialoop::InputError("cannot open camera file '" + path + "'");
    std::stringstream ss;
    ss << in.rdbuf();
    try {
        fromJson(ss.str());
    } catch (const std::exception& e) {
        throw medialoop::InputError("bad camera file '" + path + "': " + e.what());
    }
}

}  // namespace explorer
