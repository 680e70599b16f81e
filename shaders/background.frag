#version 430 core
// The sky behind the terrain, scene-linear: the same sky its ambient light and fog come from.
#include "terrain_sky.glsl"
in float v_height;
uniform float u_skyIntensity;
out vec4 o_colour;
void main()
{
    o_colour = vec4(strata_skyColour(v_height * 1.2 - 0.2) * u_skyIntensity, 1.0);
}
