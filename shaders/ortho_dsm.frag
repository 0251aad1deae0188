#version 430
// DSM cell: height above the ortho plane and the triangle seen there (index + 1, 0 =
// nothing; gl_PrimitiveID counts the triangles of the indexed draw in upload order).
in float v_h;
layout(location = 0) out float out_h;
layout(location = 1) out uint out_face;
void main() {
    out_h = v_h;
    out_face = uint(gl_PrimitiveID) + 1u;
}
