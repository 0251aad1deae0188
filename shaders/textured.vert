#version 430
// Textured mesh, unlit (gltex.render.textured).
// Inputs are per triangle corner (un-indexed): three vertices per face.
//   in_position  float32 position relative to the scene origin, metres (world frame, Z up)
//   in_uv        glTF texture coordinate: (0,0) = top-left of the image, t = row / height
//   in_label     triangle index + 1 in the caller's face order (0 is never drawn)
// Uniforms:
//   cam_from_world  Pose.relative_to(origin).matrix (OpenCV camera frame, +z ahead)
//   projection      gl_projection(canvas intrinsics, near, far)
uniform mat4 cam_from_world;
uniform mat4 projection;

in vec3 in_position;
in vec2 in_uv;
in uint in_label;

out vec2 v_uv;
out float v_depth;          // camera z, metres (perspective-correct, exact for planar faces)
flat out uint v_label;

void main() {
    vec4 p_cam = cam_from_world * vec4(in_position, 1.0);
    v_uv = in_uv;
    v_depth = p_cam.z;
    v_label = in_label;
    gl_Position = projection * p_cam;
}
