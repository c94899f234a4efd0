#version 330 core
// One triangle over the viewport (no vertex buffer): the transparency composite (oit.frag).
out float gl_ClipDistance[7];
void main() {
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
    for (int i = 0; i < 7; ++i) gl_ClipDistance[i] = 1.0;
    gl_Position = vec4(p, 0.0, 1.0);
}
