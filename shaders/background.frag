#version 430 core
#include "colour.glsl"
in vec2 v_uv;
out vec4 o_colour;
void main()
{
    vec3 top = vec3(0.30, 0.40, 0.55), bottom = vec3(0.07, 0.08, 0.10);
    o_colour = vec4(linearToSrgb(mix(bottom, top, v_uv.y) * 0.6), 1.0);
}
