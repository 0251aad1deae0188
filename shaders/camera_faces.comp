#version 430
// Every triangle in one camera's frame, for the resolve pass's ray tests and exact depth
// (shaders/resolve_labels.frag; gltex/zbuffer/buffers.py, _camera_faces): its corner a
// and edges e1 = b - a, e2 = c - a (tris, three vec4: Moller-Trumbore's inputs) and its
// plane (n, dot(n, a)) with n = cross(e1, e2) (planes), camera frame, metres: the ray
// d (d.z = 1) meets the plane at camera z = planes[f].w / dot(planes[f].xyz, d).
// The same expressions the resolve pass evaluated per pixel and candidate, once per
// triangle, so its results are the same to the bit.
layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer Positions { float pos[]; };  // camera frame
layout(std430, binding = 1) readonly buffer Faces { uint idx[]; };
layout(std430, binding = 4) writeonly buffer Planes { vec4 planes[]; };
layout(std430, binding = 5) writeonly buffer Triangles { vec4 tris[]; };  // a, e1, e2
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
    vec3 e1 = b - a, e2 = c - a;
    vec3 n = cross(e1, e2);
    planes[f] = vec4(n, dot(n, a));
    tris[3u * f] = vec4(a, 0.0);
    tris[3u * f + 1u] = vec4(e1, 0.0);
    tris[3u * f + 2u] = vec4(e2, 0.0);
}
