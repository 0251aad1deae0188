#version 430
// Label + metric depth pass. Positions are relative to the scene origin (float32);
// view = cam_from_world for origin-relative points, projection = gl_projection(K).
uniform mat4 view;
uniform mat4 projection;
in vec3 in_pos;
out float v_depth;   // camera z, metres (OpenCV frame, +z ahead)
void main() {
    vec4 cam = view * vec4(in_pos, 1.0);
    v_depth = cam.z;
    gl_Position = projection * cam;
}
