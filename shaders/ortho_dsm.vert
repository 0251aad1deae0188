#version 430
// Orthographic DSM pass (gltex.ortho.dsm): every vertex goes to its cell coordinates on
// the ortho plane; the depth test keeps the surface nearest to the viewer (largest h).
// Positions are relative to the scene origin (float32); so is `corner`, the grid's
// top-left corner, so no large world coordinate reaches float32.
uniform vec3 corner;        // top-left corner of the grid minus the scene origin, metres
uniform vec3 u_axis;        // plane frame (unit, world)
uniform vec3 v_axis;
uniform vec3 normal;        // towards the viewer
uniform float gsd;          // metres per cell
uniform vec2 tile_origin;   // (col, row) of the tile's top-left cell
uniform vec2 tile_size;     // (cols, rows) of the tile
uniform vec2 h_range;       // (h_min, h_max) metres, mapped to GL depth 1..0
in vec3 in_pos;
out float v_h;              // height above the plane towards the viewer, metres
void main() {
    vec3 d = in_pos - corner;
    float col = dot(d, u_axis) / gsd;    // cell units from the left edge
    float row = -dot(d, v_axis) / gsd;   // cell units down from the top edge
    v_h = dot(d, normal);
    // framebuffer row r = grid row r (rows read back first-row-first, as in resample.vert)
    vec2 xy = (vec2(col, row) - tile_origin) / tile_size * 2.0 - 1.0;
    float z = 1.0 - 2.0 * (v_h - h_range.x) / (h_range.y - h_range.x);
    gl_Position = vec4(xy, z, 1.0);
}
