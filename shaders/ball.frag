#version 330 core
// Sphere impostors (ball.vert): ray-sphere intersection per fragment, the depth of the hit (so
// that balls intersect each other and the surface exactly) and the mesh shader's lighting. The
// clipping plane cuts here (per fragment): behind a cut front the inside of the ball shows,
// darkened as mesh.frag darkens back faces. Writing gl_FragDepth turns off llvmpipe's early
// depth test, so every covered fragment of every ball runs this shader: it is kept short (no
// matrix products, the specular power by squaring: with pow() and two matrix products, 2,000
// balls took 1.9x as long).
in vec3 vViewPos;
flat in vec4 vSphere;
flat in vec4 vColor;

uniform vec4 uClipPlaneView;  // the clipping plane in view space (0, 0, 0, 1 when off)
uniform vec2 uDepthMap;       // z_ndc = uDepthMap.x + uDepthMap.y / z_view (perspective)
uniform float uOpacity;

layout(location = 0) out vec4 fragColor;

// Weighted blended order-independent transparency (McGuire and Bavoil 2013; Renderer.cpp):
// with uOit = 1 the translucent layers write the weighted premultiplied colour and the alpha
// (target 0, summed; its alpha multiplies the revealage) and the weighted alpha (target 1,
// summed), which the composite pass (oit.frag) divides: a result that does not depend on the
// order of the triangles (no shards of a surface's far side drawn over its near side).
uniform int uOit;
layout(location = 1) out vec4 fragWeight;

void emit(vec3 c, float a) {
    if (uOit == 1) {
        // Nearer fragments weigh more (the paper's weight from the window depth, eq. 10's range).
        float w = a * clamp(3e3 * pow(1.0 - gl_FragCoord.z * 0.9, 3.0), 1e-2, 3e3);
        fragColor = vec4(c * a * w, a);
        fragWeight = vec4(a * w);
    } else {
        fragColor = vec4(c, a);
        fragWeight = vec4(0.0);
    }
}

void main() {
    vec3 c = vSphere.xyz;
    float r = vSphere.w;
    // Ray t * D from the eye, D not normalised: |t D - c|^2 = r^2.
    vec3 D = vViewPos;
    float a = dot(D, D);
    float b = dot(D, c);
    float disc = b * b - a * (dot(c, c) - r * r);
    if (disc < 0.0) discard;
    float q = sqrt(disc);
    float t = (b - q) / a;
    bool back = false;
    vec3 p = t * D;
    if (t <= 0.0 || dot(uClipPlaneView.xyz, p) + uClipPlaneView.w < 0.0) {
        // The front hit is behind the eye or cut away: the far side, seen from inside.
        t = (b + q) / a;
        p = t * D;
        if (t <= 0.0 || dot(uClipPlaneView.xyz, p) + uClipPlaneView.w < 0.0) discard;
        back = true;
    }
    float z = uDepthMap.x + uDepthMap.y / p.z;
    if (z < -1.0 || z > 1.0) discard;
    gl_FragDepth = 0.5 * z + 0.5;

    vec3 n = (p - c) / r;
    if (back) n = -n;
    vec3 V = -D * inversesqrt(a);
    // mesh.frag's head light and fill light.
    const vec3 L1 = vec3(0.30406, 0.39094, 0.86874);   // normalize(0.35, 0.45, 1.0)
    const vec3 L2 = vec3(-0.76822, -0.38411, 0.51215); // normalize(-0.6, -0.3, 0.4)
    float diff = max(dot(n, L1), 0.0) + 0.35 * max(dot(n, L2), 0.0);
    float s = max(dot(reflect(-L1, n), V), 0.0);
    float s2 = s * s, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8;
    float spec = s16 * s16 * s8;  // s^40
    vec3 col = vColor.rgb * (0.22 + 0.70 * diff) + vec3(0.18) * spec;
    if (back) col *= 0.55;
    emit(col, uOpacity);
}
