#version 430 core
// The view transform through OpenColorIO: exposure, then OCIO's display/view function (its GLSL and
// LUT samplers are inserted at the marker below by render/OcioDisplayPass.cpp). Debug views pass through.
// STRATA_OCIO_FUNCTIONS
in vec2 v_uv;
uniform sampler2D u_scene;
uniform float u_exposure; // stops
uniform int u_raw;
out vec4 o_colour;
void main()
{
    vec4 c = texture(u_scene, v_uv);
    if (u_raw != 0) {
        o_colour = vec4(clamp(c.rgb, 0.0, 1.0), 1.0);
        return;
    }
    o_colour = vec4(OCIODisplay(vec4(c.rgb * exp2(u_exposure), 1.0)).rgb, 1.0);
}
