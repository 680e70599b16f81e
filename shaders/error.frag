#version 430 core
// Drawn instead of a shader that failed to build: loud magenta stripes, so nobody mistakes a broken
// shader for a dark scene. The build error itself goes to the status bar or stderr.
out vec4 o_colour;
void main()
{
    float stripe = step(0.5, fract((gl_FragCoord.x + gl_FragCoord.y) / 24.0));
    o_colour = vec4(mix(vec3(1.0, 0.0, 1.0), vec3(0.25, 0.0, 0.25), stripe), 1.0);
}
