#version 330 core
// Lines and points: wireframes, extraordinary vertices, foot/touch points, normal line.
layout(location = 0) in vec3 aPosition;
layout(location = 2) in vec4 aColor;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProj;
uniform vec4 uClipPlane;
uniform float uPointSize;
uniform float uDepthBias;  // moves lines this fraction of their distance towards the eye (same pixel)

out vec4 vColor;

out float gl_ClipDistance[7];  // 0: the clipping plane, 1..6: the outer-MA box

void main() {
    vec4 w = uModel * vec4(aPosition, 1.0);
    vColor = aColor;
    gl_ClipDistance[0] = dot(uClipPlane, w);
    for (int i = 1; i <= 6; ++i) gl_ClipDistance[i] = 1.0;  // the outer-MA box: meshes only
    vec4 v = uView * w;
    v.xyz *= 1.0 - uDepthBias;
    gl_Position = uProj * v;
    gl_PointSize = uPointSize;
}
