// The orbit camera about any up axis: the eye orbits in the plane normal to it, the up axis
// projects to the screen's up direction, pan keeps the target in that frame, and the axis
// survives a save/load round trip; a bad axis is refused.
#include "Camera.h"

#include "medialoop/base/Errors.h"

#include <glm/glm.hpp>
#include <gtest/gtest.h>

using explorer::Camera;

TEST(CameraUpAxis, OrbitsAboutTheChosenAxis) {
    for (int up = 0; up < 3; ++up) {
        Camera c;
        c.up = up;
        c.frame(glm::vec3(-1), glm::vec3(1));
        const glm::vec3 u = c.upVector();
        EXPECT_FLOAT_EQ(u[up], 1.0f);
        // pitch is the elevation above the plane normal to the up axis, for any yaw
        for (float yaw : {0.0f, 1.0f, 2.5f}) {
            c.yaw = yaw;
            const glm::vec3 d = glm::normalize(c.eye() - c.target);
            EXPECT_NEAR(glm::dot(d, u), std::sin(c.pitch), 1e-5f) << up;
        }
        // The up axis points up on the screen: in eye space it has a positive y and no x.
        const glm::vec4 e = c.view() * glm::vec4(u, 0.0f);
        EXPECT_GT(e.y, 0.5f) << up;
        EXPECT_NEAR(e.x, 0.0f, 1e-5f) << up;
        // A vertical drag moves the target along the screen's up, a horizontal one not.
        const glm::vec3 t0 = c.target;
        c.pan(10, 0, 100);
        EXPECT_NEAR(glm::dot(c.target - t0, u), 0.0f, 1e-5f) << up;
        c.pan(0, -10, 100);
        EXPECT_LT(glm::dot(c.target - t0, u), 0.0f) << up;
    }
}

TEST(CameraUpAxis, SurvivesTheJsonRoundTripAndRejectsBadAxes) {
    Camera a;
    a.up = 1;
    a.yaw = 0.3f;
    Camera b;
    b.fromJson(a.toJson());
    EXPECT_EQ(b.up, 1);
    EXPECT_NEAR(glm::length(a.eye() - b.eye()), 0.0f, 1e-5f);
    // A camera file from before the option (no "up") stays z-up.
    Camera c;
    c.fromJson(R"({"target": [0, 0, 0], "distance": 3, "yaw": 0.5, "pitch": 0.2})");
    EXPECT_EQ(c.up, 2);
    EXPECT_EQ(Camera::parseUp("x"), 0);
    EXPECT_THROW(Camera::parseUp("w"), medialoop::InputError);
    EXPECT_ANY_THROW(c.fromJson(R"({"target": [0, 0, 0], "distance": 3, "yaw": 0.5, "pitch": 0.2, "up": "q"})"));
}

// Issue 22: cameras that render a blank image with exit 0 are refused.
TEST(CameraJson, OutOfRangeViewsAreRefused) {
    Camera c;
    for (const char* bad : {R"({"target": [1e39, 0, 0], "distance": 3, "yaw": 0.5, "pitch": 0.2})",
                            R"({"target": [0, 0, 0], "distance": 1e39, "yaw": 0.5, "pitch": 0.2})",
                            R"({"target": [0, 0, 0], "distance": 1e-44, "yaw": 0.5, "pitch": 0.2})",
                            R"({"target": [0, 0, 0], "distance": 3, "yaw": 1e39, "pitch": 0.2})"}) {
        SCOPED_TRACE(bad);
        EXPECT_ANY_THROW(c.fromJson(bad));
    }
    EXPECT_NO_THROW(c.fromJson(R"({"target": [0.5, 0, 0], "distance": 3, "yaw": 0.5, "pitch": 0.2})"));
    const std::string deep = std::string(200000, '[') + std::string(200000, ']');
    EXPECT_THROW(c.fromJson(deep), medialoop::InputError);
}

// Issue 23: fly-to-EV kept the old view direction (the EV on the silhouette, or the eye inside
// the surface); it now looks down the EV's limit normal: the eye on the side the normal points to.
TEST(Camera, LookFromPutsTheEyeAlongTheGivenDirection) {
    for (int up = 0; up < 3; ++up)
        for (const glm::vec3& n : {glm::vec3(0.3f, -0.8f, 0.5f), glm::vec3(-1, 0, 0), glm::vec3(0.1f, 0.2f, -0.97f)}) {
            explorer::Camera c;
            c.up = up;
            c.target = glm::vec3(1, 2, 3);
            c.distance = 4;
            c.lookFrom(n);
            const glm::vec3 d = glm::normalize(c.eye() - c.target), want = glm::normalize(n);
            if (std::abs(want[up]) < 0.99f) {
                EXPECT_GT(glm::dot(d, want), 0.9999f) << "up " << up;
            }
            EXPECT_NEAR(glm::length(c.eye() - c.target), 4.0f, 1e-4f);
        }
}
