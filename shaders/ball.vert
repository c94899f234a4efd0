#version 330 core
// Sphere impostors (the balls layer): one view-facing quad per ball, instanced; the fragment
// shader (ball.frag) intersects the eye ray with the sphere and writes its depth and normal.
// The quad lies in a plane perpendicular to the eye-centre axis at distance e from the eye, the
// ball's nearest point or just beyond the near plane if that is nearer, half-side
// e r / sqrt(d^2 - r^2): the eye's tangent cone's circle in that plane, so it covers the
// silhouette exactly under perspective (a square around a circle).
layout(location = 0) in vec2 aCorner;        // (+-1, +-1)
layout(location = 1) in vec4 aSphere;        // per instance: centre (world), radius
layout(location = 2) in vec4 aColor;         // per instance

uniform mat4 uView;
uniform mat4 uProj;

out vec3 vViewPos;                 // on the quad, view space
flat out vec4 vSphere;             // centre (view space), radius
flat out vec4 vColor;

out float gl_ClipDistance[7];      // the planes are applied per fragment (ball.frag)

void main() {
    vec3 c = (uView * vec4(aSphere.xyz, 1.0)).xyz;
    float r = aSphere.w;
    float d = length(c);
    vec3 axis = c / max(d, 1e-30);
    // Any two directions perpendicular to the axis.
    vec3 helper = abs(axis.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 u = normalize(cross(helper, axis));
    vec3 v = cross(axis, u);
    float near = uProj[3][2] / (uProj[2][2] - 1.0);
    float e = max(d - r, 1.01 * near);
    // The eye inside (or nearly on) the ball: a quad over the whole view.
    float s = d > 1.0001 * r ? e * r / sqrt(d * d - r * r) : 1e3 * e;
    vec3 p = axis * e + s * (aCorner.x * u + aCorner.y * v);
    vViewPos = p;
    vSphere = vec4(c, r);
    vColor = aColor;
    for (int i = 0; i < 7; ++i) gl_ClipDistance[i] = 1.0;
    gl_Position = uProj * vec4(p, 1.0);
}
