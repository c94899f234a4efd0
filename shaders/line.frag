#version 330 core
in vec4 vColor;

uniform int uColorMode;  // 0: uColor, 1: vertex colour
uniform vec4 uColor;
uniform float uOpacity;
uniform int uRoundPoints;

out vec4 fragColor;

void main() {
    if (uRoundPoints == 1) {
        vec2 d = gl_PointCoord - vec2(0.5);
        if (dot(d, d) > 0.25) discard;
    }
    vec3 c = uColorMode == 1 ? vColor.rgb : uColor.rgb;
    fragColor = vec4(c, uOpacity);
}
