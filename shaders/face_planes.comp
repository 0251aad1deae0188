#version 430
// Each triangle's plane in one camera's frame, for the resolve pass's exact depth
// (shaders/resolve_labels.frag, DEPTH): planes[f] = (n, dot(n, a)) with
// n = cross(b - a, c - a) of its corners a, b, c (camera frame, metres), so the ray
// d (d.z = 1) meets the plane at camera z = planes[f].w / dot(planes[f].xyz, d).
// The same expressions the resolve pass evaluated per pixel, once per triangle.
layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer Positions { float pos[]; };  // camera frame
layout(std430, binding = 1) readonly buffer Faces { uint idx[]; };
layout(std430, binding = 4) writeonly buffer Planes { vec4 planes[]; };
uniform uint n_faces;

vec3 vertex_cam(uint v) {
    return vec3(pos[3u * v], pos[3u * v + 1u], pos[3u * v + 2u]);
}

void main() {
    uint f = gl_GlobalInvocationID.x;
    if (f >= n_faces) return;
    vec3 a = vertex_cam(idx[3u * f]);
    vec3 b = vertex_cam(idx[3u * f + 1u]);
    vec3 c = vertex_cam(idx[3u * f + 2u]);
    vec3 n = cross(b - a, c - a);
    planes[f] = vec4(n, dot(n, a));
}
