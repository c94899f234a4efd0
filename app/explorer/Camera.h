#pragma once
// Orbit camera around a target: yaw/pitch/distance about the up axis (z by default; meshes
// from other tools are often y-up), pan moves the target. Saved as JSON.
#include <glm/glm.hpp>
#include <string>

namespace explorer {

struct Camera {
    glm::vec3 target{0.0f};
    float distance = 5.0f;
    int up = 2;           // the up axis: 0 x, 1 y, 2 z
    float yaw = 0.7f;     // radians, around the up axis
    float pitch = 0.45f;  // radians, above the plane normal to it
    float fovDeg = 35.0f;
    float sceneRadius = 1.0f;  // sets the near/far planes

    // Home view, restored by reset(): set by frame().
    glm::vec3 homeTarget{0.0f};
    float homeDistance = 5.0f, homeYaw = 0.7f, homePitch = 0.45f;

    // Looks at the box [LO, HI] from the current direction so that it fills the view; the
    // result becomes the home view.
    void frame(const glm::vec3& lo, const glm::vec3& hi);
    void reset();
    void orbit(float dYaw, float dPitch);
    // Moves the target by a drag of (DX, DY) pixels in a viewport VIEWPORT_H pixels tall.
    void pan(float dx, float dy, float viewportH);
    void zoom(float steps);  // wheel steps, positive: closer
    // Yaw and pitch that put the eye on the side DIR points to (|DIR| > 0), as far as the
    // pitch limit allows: a view down a surface normal.
    void lookFrom(const glm::vec3& dir);

    glm::vec3 upVector() const;
    glm::vec3 eye() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    // World-space ray through pixel (PX, PY) (origin top-left) of a W x H viewport.
    void ray(float px, float py, int w, int h, glm::vec3& origin, glm::vec3& dir) const;

    // "x", "y" or "z" (throws medialoop::InputError otherwise).
    static int parseUp(const std::string& name);

    std::string toJson() const;
    // Throws std::runtime_error on malformed JSON.
    void fromJson(const std::string& text);
    void save(const std::string& path) const;
    // Throws medialoop::InputError if the file is missing or malformed.
    void load(const std::string& path);
};

}  // namespace explorer
