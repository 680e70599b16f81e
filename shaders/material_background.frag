#version 430 core
// Behind each material pane: a neutral studio backdrop, darker towards the pane's bottom, so that no hue
// of the background competes with the material being judged. u_pane: the pane (x, y, w, h) in pixels of
// the framebuffer being drawn.
uniform vec4 u_pane;
out vec4 o_colour;
void main()
{
    vec2 p = (gl_FragCoord.xy - u_pane.xy) / u_pane.zw;
    float r = length((p - vec2(0.5, 0.65)) * vec2(1.0, 1.3));
    o_colour = vec4(vec3(mix(0.16, 0.035, clamp(r, 0.0, 1.0))), 1.0);
}
