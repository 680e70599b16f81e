#version 430 core
// The sky gradient behind the terrain, scene-linear.
in float v_height;
out vec4 o_colour;
void main()
{
    vec3 top = vec3(0.30, 0.40, 0.55), bottom = vec3(0.07, 0.08, 0.10);
    o_colour = vec4(mix(bottom, top, v_height) * 0.2, 1.0);
}
