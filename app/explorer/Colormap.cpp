#include "Colormap.h"

#include <algorithm>
#include <cmath>

namespace explorer {

glm::vec3 viridis(float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    // Polynomial fit of viridis by Matt Zucker (CC0, shadertoy WlfXRN).
    const glm::vec3 c0(0.2777273272234177f, 0.005407344544966578f, 0.3340998053353061f);
    const glm::vec3 c1(0.1050930431085774f, 1.404613529898575f, 1.384590162594685f);
    const glm::vec3 c2(-0.3308618287255563f, 0.214847559468213f, 0.09509516302823659f);
    const glm::vec3 c3(-4.634230498983486f, -5.799100973351585f, -19.33244095627987f);
    const glm::vec3 c4(6.228269936347081f, 14.17993336680509f, 56.69055260068105f);
    const glm::vec3 c5(4.776384997670288f, -13.74514537774601f, -65.35303263337234f);
    const glm::vec3 c6(-5.435455855934631f, 4.645852612178535f, 26.3124352495832f);
    const glm::vec3 c = c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * (c5 + t * c6)))));
    return glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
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

glm::vec3 depthColor(int d, int maxDepth) { return viridis(maxDepth > 0 ? float(d) / float(maxDepth) : 0.0f); }

glm::vec3 categorical(int i) { return hsvToRgb(0.13f + 0.618034f * float(i), 0.55f, 0.92f); }

glm::vec3 valenceColor(int valence) {
    switch (valence) {
        case 3: return {0.90f, 0.15f, 0.15f};
        case 4: return {1.00f, 0.55f, 0.10f};
        case 5: return {0.95f, 0.85f, 0.10f};
        case 6: return {0.60f, 0.60f, 0.60f};
        case 7: return {0.10f, 0.80f, 0.90f};
        case 8: return {0.20f, 0.35f, 1.00f};
        default: return valence < 3 ? glm::vec3(0.5f, 0.0f, 0.0f) : glm::vec3(0.90f, 0.20f, 0.90f);
    }
}

}  // namespace explorer
