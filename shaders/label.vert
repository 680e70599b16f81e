#version 430 core
// Label boxes and glyphs (render/LabelText.cpp), in whole-image pixels mapped onto this tile.
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in vec2 a_texel; // atlas texels; negative for the box
layout(location = 2) in vec4 a_colour;
uniform vec4 u_tile; // x, y, width, height of the tile in whole-image pixels
out vec2 v_texel;
out vec4 v_colour;
void main()
{
    v_texel = a_texel;
    v_colour = a_colour;
    gl_Position = vec4((a_pixel - u_tile.xy) / u_tile.zw * 2.0 - 1.0, 0.0, 1.0);
}
