#version 430
// Label buffer: triangle index + 1 (0 = nothing). gl_PrimitiveID counts the triangles
// of the indexed draw call, which is the mesh's face order.
in float v_depth;
layout(location = 0) out uint out_label;
layout(location = 1) out float out_depth;
void main() {
    out_label = uint(gl_PrimitiveID) + 1u;
    out_depth = v_depth;
}
