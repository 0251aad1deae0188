#version 430
// Unlit textured output (gltex.render.textured). One texture per draw call: faces are
// grouped by texture index on the CPU and each group is drawn with its texture bound to
// unit 0. Textures were uploaded with image row 0 first, so texture coordinate
// t = row / height and the glTF UV (0,0) = top-left is used as is (no flip).
// Attachments: 0 RGBA colour (alpha 1 where drawn, the clear value 0 elsewhere),
//              1 R32UI label (triangle index + 1, 0 = nothing),
//              2 R32F metric depth along camera z (0 = nothing).
in vec2 v_uv;
in float v_depth;
flat in uint v_label;

uniform sampler2D albedo;
uniform int use_texture;    // 0: draw flat_color (faces without a texture)
uniform vec4 flat_color;

layout(location = 0) out vec4 out_color;
layout(location = 1) out uint out_label;
layout(location = 2) out float out_depth;

void main() {
    vec3 c = (use_texture != 0) ? texture(albedo, v_uv).rgb : flat_color.rgb;
    out_color = vec4(c, 1.0);
    out_label = v_label;
    out_depth = v_depth;
}
