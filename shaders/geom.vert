#version 330 core
// Geometry: pixel coordinates (origin top left, y down) to clip space; passes the flat colour
// and the colour-map coordinates (t, map row; row -1 means flat colour).
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_ab;
layout(location = 2) in vec4 a_color;
uniform vec2 u_size;
out vec4 v_color;
out vec2 v_ab;
void main()
{
    v_color = a_color;
    v_ab = a_ab;
    // y is not flipped: the framebuffer's first row is the image's top row, so that
    // glReadPixels returns the rows top to bottom without a copy.
    gl_Position = vec4(2.0 * a_pos.x / u_size.x - 1.0, 2.0 * a_pos.y / u_size.y - 1.0, 0.0, 1.0);
}
