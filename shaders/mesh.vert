#version 330 core
// Shaded triangles: limit surface, MA soups, spheres, eps-sampled mesh.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;
layout(location = 3) in float aScalar;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProj;
uniform vec4 uClipPlane;  // world space; gl_ClipDistance is used only when GL_CLIP_DISTANCE0 is on
// 1: clip to [uBoxMin, uBoxMax] (the outer MA): distances 1..6 cut its triangles, some spanning
// the sentinel radius of unbounded spheres (1e6 D), to the box before rasterisation, where a
// fragment discard alone had llvmpipe shade and drop them over the whole screen.
uniform int uBoxClip;
uniform vec3 uBoxMin;
uniform vec3 uBoxMax;

out vec3 vWorld;
out vec3 vViewPos;
out vec3 vNormal;  // view space
out vec4 vColor;
out float vScalar;

out float gl_ClipDistance[7];  // 0: the clipping plane, 1..6: the outer-MA box

void main() {
    vec4 w = uModel * vec4(aPosition, 1.0);
    vec4 v = uView * w;
    vWorld = w.xyz;
    vViewPos = v.xyz;
    vNormal = mat3(uView * uModel) * aNormal;
    vColor = aColor;
    vScalar = aScalar;
    gl_ClipDistance[0] = dot(uClipPlane, w);
    for (int i = 0; i < 3; ++i) {
        gl_ClipDistance[1 + i] = uBoxClip == 1 ? w[i] - uBoxMin[i] : 1.0;
        gl_ClipDistance[4 + i] = uBoxClip == 1 ? uBoxMax[i] - w[i] : 1.0;
    }
    gl_Position = uProj * v;
}
