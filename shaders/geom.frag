#version 330 core
// Geometry: flat colour (map row b < 0), or the colour map (256 x 2 texture: row 0
// sequential, row 1 diverging) at the interpolated value t = a, clamped to [0, 1] (at partly
// covered multisampled edge pixels t is extrapolated slightly). b is the same at all three
// vertices, so the test between the two cases is exact.
in vec4 v_color;
in vec2 v_ab;
uniform sampler2D u_cmap;
out vec4 o_color;
void main()
{
    if (v_ab.y < -0.5) {
        o_color = v_color;
    } else {
        float t = clamp(v_ab.x, 0.0, 1.0);
        o_color = texture(u_cmap, vec2((0.5 + t * 255.0) / 256.0, (floor(v_ab.y + 0.5) + 0.5) / 2.0));
    }
}
