#version 430
noperspective in vec3 v_bary;
layout(location = 0) out vec4 out_bary;
void main() {
    out_bary = vec4(v_bary, 1.0);
}
