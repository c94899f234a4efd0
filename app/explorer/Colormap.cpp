#include "Colormap.h"
#include "medialoop/base/Colormap.h"

#include <algorithm>
#include <cmath>

namespace explorer {

glm::vec3 viridis(float t) {
    const medialoop::Vec3 c = medialoop::viridis(t);
    return {float(c.x()), float(c.y()), float(c.z())};
}

const std::array<glm::vec3, 256>& viridisLut() {
    static const std::array<glm::vec3, 256> lut = [] {
        std::array<glm::vec3, 256> a{};
        for (int i = 0; i < 256; ++i) a[i] = viridis(float(i) / 255.0f);
        return a;
    }();
    return lut;
}

glm::vec3 hsvToRgb(float h, float s, float v) {
    h = h - std::floor(h);
    const float hh = h * 6.0f;
    const int i = int(hh) % 6;
    const float f = hh - std::floor(hh);
    const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    switch (i) {
        case 0: return {v, t, p};
        case 1: return {q, v, p};
        case 2: return {p, v, t};
        case 3: return {p, q, v};
        case 4: return {t, p, v};
        default: return {v, p, q};
    }
}

glm::vec3 depthColor(int d, int maxDepth) {
    const medialoop::Vec3 c = medialoop::depthColour(d, maxDepth);
    return {float(c.x()), float(c.y()), float(c.z())};
}

glm::vec3 sphereStatusColor(int status) {
    switch (status) {
        case 0: return {0.62f, 0.62f, 0.64f};
        case 1: return {0.55f, 0.80f, 1.00f};
        case 2: return {1.00f, 0.85f, 0.10f};
        case 3: return {0.60f, 0.25f, 0.95f};
        case 4: return {0.95f, 0.25f, 0.95f};
        default: return {0.0f, 0.0f, 0.0f};
    }
}

glm::vec3 diverging(float t) {
    t = std::clamp(t, -1.0f, 1.0f);
    const glm::vec3 blue(0.23f, 0.30f, 0.75f), white(0.92f, 0.92f, 0.92f), red(0.71f, 0.02f, 0.15f);
    return t < 0 ? glm::mix(white, blue, -t) : glm::mix(white, red, t);
}

glm::vec3 categorical(int i) { return hsvToRgb(0.13f + 0.618034f * float(i), 0.55f, 0.92f); }

glm::vec3 valenceColor(int valence) {
    switch (valence) {
        case 3: return {0.90f, 0.15f, 0.15f};
        case 4: return {1.00f, 0.55f, 0.10f};
        case 5: return {0.20f, 0.72f, 0.25f};  // not the focal status' yellow
        case 6: return {0.60f, 0.60f, 0.60f};
        case 7: return {0.10f, 0.80f, 0.90f};
        case 8: return {0.20f, 0.35f, 1.00f};
        default: return valence < 3 ? glm::vec3(0.5f, 0.0f, 0.0f) : glm::vec3(0.55f, 0.33f, 0.12f);  // not singular's magenta
    }
}

}  // namespace explorer
