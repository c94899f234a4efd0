#version 330 core
// Lines and points: wireframes, extraordinary vertices, foot/touch points, normal line.
layout(location = 0) in vec3 aPosition;
layout(location = 2) in vec4 aColor;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProj;
uniform vec4 uClipPlane;
uniform float uPointSize;
uniform float uDepthBias;  // pulls lines towards the camera so they win over the surface

out vec4 vColor;

void main() {
    vec4 w = uModel * vec4(aPosition, 1.0);
    vColor = aColor;
    gl_ClipDistance[0] = dot(uClipPlane, w);
    vec4 p = uProj * (uView * w);
    p.z -= uDepthBias * p.w;
    gl_Position = p;
    gl_PointSize = uPointSize;
}
