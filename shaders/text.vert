#version 330 core
// Text: pixel-aligned glyph quads; a_ab are atlas texel coordinates.
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_ab;
layout(location = 2) in vec4 a_color;
uniform vec2 u_size;
uniform vec2 u_atlas_size;
out vec4 v_color;
out vec2 v_uv;
void main()
{
    v_color = a_color;
    v_uv = a_ab / u_atlas_size;
    // y is not flipped: the framebuffer's first row is the image's top row, so that
    // glReadPixels returns the rows top to bottom without a copy.
    gl_Position = vec4(2.0 * a_pos.x / u_size.x - 1.0, 2.0 * a_pos.y / u_size.y - 1.0, 0.0, 1.0);
}
