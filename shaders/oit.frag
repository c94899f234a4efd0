#version 330 core
// Weighted blended OIT's composite (mesh.frag's emit()): the weighted average colour of the
// translucent fragments over the opaque scene, covering 1 - revealage of it; premultiplied, so
// that a transparent background (--transparent) keeps the translucent layers' coverage.
uniform sampler2D uAccum;   // rgb: sum of c a w, a: product of (1 - a) (the revealage)
uniform sampler2D uWeight;  // r: sum of a w
out vec4 fragColor;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 accum = texelFetch(uAccum, px, 0);
    float revealage = accum.a;
    if (revealage >= 1.0) discard;  // no translucent fragment here
    vec3 average = accum.rgb / max(texelFetch(uWeight, px, 0).r, 1e-5);
    fragColor = vec4(average * (1.0 - revealage), 1.0 - revealage);
}
