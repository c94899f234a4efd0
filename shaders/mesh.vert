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

out vec3 vWorld;
out vec3 vViewPos;
out vec3 vNormal;  // view space
out vec4 vColor;
out float vScalar;

void main() {
    vec4 w = uModel * vec4(aPosition, 1.0);
    vec4 v = uView * w;
    vWorld = w.xyz;
    vViewPos = v.xyz;
    vNormal = mat3(uView * uModel) * aNormal;
    vColor = aColor;
    vScalar = aScalar;
    gl_ClipDistance[0] = dot(uClipPlane, w);
    gl_Position = uProj * v;
}
