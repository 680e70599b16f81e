#version 430 core
// The glyph atlas holds coverage (anti-aliased white on black); the box is a flat colour.
in vec2 v_texel;
in vec4 v_colour;
layout(binding = 0) uniform sampler2D u_atlas;
uniform vec2 u_atlasSize;
out vec4 o_colour;
void main()
{
    float coverage = v_texel.x < 0.0 ? 1.0 : texture(u_atlas, v_texel / u_atlasSize).r;
    o_colour = vec4(v_colour.rgb, v_colour.a * coverage);
}
