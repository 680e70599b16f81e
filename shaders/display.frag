#version 430 core
// The view transform from the scene-linear HDR target to the display: exposure, a filmic curve, the sRGB
// encoding. Debug views pass through with the encoding only. The OCIO display/view pass replaces this
// when the colour pipeline lands.
#include "colour.glsl"
in vec2 v_uv;
uniform sampler2D u_scene;
uniform float u_exposure; // stops
uniform int u_raw;
out vec4 o_colour;
void main()
{
    vec3 c = texture(u_scene, v_uv).rgb;
    if (u_raw != 0) {
        o_colour = vec4(clamp(c, 0.0, 1.0), 1.0);
        return;
    }
    o_colour = vec4(linearToSrgb(filmic(c * exp2(u_exposure))), 1.0);
}
