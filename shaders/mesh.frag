#version 330 core
in vec3 vWorld;
in vec3 vViewPos;
in vec3 vNormal;
in vec4 vColor;
in float vScalar;

uniform int uColorMode;      // 0: uColor, 1: vertex colour, 2: colour map of the scalar,
                             // 3: zebra (reflection lines), 4: isophotes
uniform float uStripes;      // modes 3, 4: black-white stripe pairs over the half circle
uniform vec4 uColor;
uniform float uOpacity;
uniform sampler2D uColormap; // 256 x 1 viridis
uniform float uScalarMin;
uniform float uScalarMax;
uniform int uScalarLog;
uniform int uFlatShading;    // 1: face normals from derivatives, facing the viewer (MA soups)
uniform int uBoxClip;        // 1: discard outside [uBoxMin, uBoxMax] (outer MA)
uniform vec3 uBoxMin;
uniform vec3 uBoxMax;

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

// Black-white stripes of the parameter S (one pair per unit), antialiased over a pixel's
// change of S; 1 white, 0 black.
float stripes(float s) {
    float w = clamp(fwidth(s), 1e-4, 0.5);
    float d = abs(fract(s) - 0.5);  // 0 in the middle of a pair, 0.5 at its ends
    return clamp((0.25 - d) / w + 0.5, 0.0, 1.0);
}

void main() {
    // The exact cut (the clip distances' vertices carry float round-off of the far sentinel
    // vertices).
    if (uBoxClip == 1 && (any(lessThan(vWorld, uBoxMin)) || any(greaterThan(vWorld, uBoxMax))))
        discard;

    vec3 base = uColor.rgb;
    if (uColorMode == 1) {
        base = vColor.rgb;
    } else if (uColorMode == 2) {
        float t;
        if (uScalarLog == 1) {
            float lo = log(max(uScalarMin, 1e-30));
            float hi = log(max(uScalarMax, 1e-30));
            t = (log(max(vScalar, 1e-30)) - lo) / max(hi - lo, 1e-30);
        } else {
            t = (vScalar - uScalarMin) / max(uScalarMax - uScalarMin, 1e-30);
        }
        base = texture(uColormap, vec2(clamp(t, 0.0, 1.0) * (255.0 / 256.0) + 0.5 / 256.0, 0.5)).rgb;
    }

    vec3 V = normalize(-vViewPos);
    vec3 n;
    bool back = false;
    if (uFlatShading == 1) {
        n = normalize(cross(dFdx(vViewPos), dFdy(vViewPos)));
        if (dot(n, V) < 0.0) n = -n;
    } else {
        n = normalize(vNormal);
        if (!gl_FrontFacing) { n = -n; back = true; }
    }

    if (uColorMode == 3 || uColorMode == 4) {
        // Zebra: the eye ray reflected off the surface looks into an environment of horizontal
        // light bands fixed to the camera (as in CAD zebra tools); the stripe is the
        // reflection's elevation angle (poles only where it points straight up or down). Isophotes: stripes of constant angle
        // between the normal and a fixed view-space direction. Both follow the normal, so a
        // kink or jump of a stripe is a G1 (tangent-plane) defect, a kink of its width G2.
        float s;
        if (uColorMode == 3) {
            vec3 r = reflect(-V, n);
            s = (asin(clamp(r.y, -1.0, 1.0)) / 3.14159265 + 0.5) * uStripes;
        } else {
            s = acos(clamp(dot(n, normalize(vec3(0.3, 0.5, 0.81))), -1.0, 1.0)) / 3.14159265 * uStripes;
        }
        vec3 zc = mix(vec3(0.06), vec3(0.97), stripes(s));
        if (back) zc *= 0.55;
        emit(zc, uOpacity);
        return;
    }

    // Head light plus a weaker fill light, both in view space.
    vec3 L1 = normalize(vec3(0.35, 0.45, 1.0));
    vec3 L2 = normalize(vec3(-0.6, -0.3, 0.4));
    float diff = max(dot(n, L1), 0.0) + 0.35 * max(dot(n, L2), 0.0);
    float spec = pow(max(dot(reflect(-L1, n), V), 0.0), 40.0);
    vec3 c = base * (0.22 + 0.70 * diff) + vec3(0.18) * spec;
    if (back) c *= 0.55;  // inside of a clipped surface
    emit(c, uOpacity);
}
