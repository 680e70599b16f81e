#version 430 core
// The density function at arbitrary points: CPU/GPU parity tests and picking.
layout(local_size_x = 64) in;

#include "density_gpu.glsl"

layout(std430, binding = 1) readonly buffer Points
{
    vec4 u_points[];
};
layout(std430, binding = 2) writeonly buffer Values
{
    float u_values[];
};
uniform uint u_count;

void main()
{
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    u_values[i] = strata_density(u_points[i].xyz);
}
