#version 330 core
// Text: glyph coverage from the single-channel atlas (nearest texel) times the colour.
in vec4 v_color;
in vec2 v_uv;
uniform sampler2D u_atlas;
out vec4 o_color;
void main()
{
    float coverage = texture(u_atlas, v_uv).r;
    o_color = vec4(v_color.rgb, v_color.a * coverage);
}
