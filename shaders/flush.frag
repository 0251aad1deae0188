#version 430
// GLContext.drop_released: a draw that samples nothing, so the driver drops the state
// (sampler views, framebuffer) that kept released textures' storage alive.
out vec4 colour;
void main() {
    colour = vec4(0.0);
}
