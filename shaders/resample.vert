#version 430
// Texture-space pass: each triangle is drawn at its texel coordinates in a texture page
// and carries its origin-relative 3D position, so every texel knows its surface point.
uniform vec2 page_size;        // texels (width, height)
in vec2 in_texel;              // texel coordinates in the page, x right, y down
in vec3 in_pos;                // world position minus scene origin, metres
in vec3 in_normal;             // unit face normal (outward)
in uvec2 in_layers;            // up to 8 candidate photo layers, one byte each, 255 = end
in uint in_primary;            // layer of the triangle's own photo (atlas mode), 255 = none
noperspective out vec3 v_pos;
flat out vec3 v_normal;
flat out uvec2 v_layers;
flat out uint v_primary;
void main() {
    v_primary = in_primary;
    v_pos = in_pos;
    v_normal = in_normal;
    v_layers = in_layers;
    // framebuffer row r = texture row r (rows read back top first, as everywhere in gltex)
    gl_Position = vec4(in_texel / page_size * 2.0 - 1.0, 0.0, 1.0);
}
