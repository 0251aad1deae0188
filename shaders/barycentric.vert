#version 430
// Debug/test program: draws triangles given in camera coordinates (OpenCV frame)
// and writes screen-space (noperspective) barycentric coordinates, so a test can
// locate where the rasteriser put each vertex to sub-pixel accuracy.
uniform mat4 projection;   // gl_projection(K, near, far), column-major
in vec3 in_cam;            // camera coordinates, metres
in vec3 in_bary;           // (1,0,0), (0,1,0), (0,0,1) at the three corners
noperspective out vec3 v_bary;
void main() {
    v_bary = in_bary;
    gl_Position = projection * vec4(in_cam, 1.0);
}
