#version 430 core
// Pass 1 of GPU marching cubes: the density at every sample point of the batch's blocks. Points on a face
// two blocks share are written by both, with the same value.
layout(local_size_x = 256) in;

#include "density_gpu.glsl"
#include "mc_common.glsl"

void main()
{
    ivec3 q;
    int job;
    if (!strata_jobInvocation(strata_cells + 1, q, job)) return;
    ivec3 g = u_jobs[job].firstPoint.xyz + q;
    // The CPU grid's arithmetic (origin + spacing * index), so both sample the same points.
    vec3 p = u_gridOrigin + u_gridSpacing * vec3(g);
    u_field[(g.z * u_points.y + g.y) * u_points.x + g.x] = strata_density(p);
}
