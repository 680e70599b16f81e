#version 430 core
// Between the density and the vertex passes: every 4th sample of the field per axis, for long occlusion
// rays on drivers where evaluating the density function per sample is too slow (core's AO does the same,
// core/AmbientOcclusion.cpp; GpuTerrainMesher says when).
layout(local_size_x = 256) in;

#include "mc_common.glsl"

layout(std430, binding = 7) writeonly buffer CoarseField
{
    float u_coarse[];
};
uniform ivec3 u_coarsePoints;
uniform int u_coarseStride;

void main()
{
    int i = int(gl_GlobalInvocationID.x);
    if (i >= u_coarsePoints.x * u_coarsePoints.y * u_coarsePoints.z) return;
    ivec3 c = ivec3(i % u_coarsePoints.x, (i / u_coarsePoints.x) % u_coarsePoints.y,
                    i / (u_coarsePoints.x * u_coarsePoints.y));
    u_coarse[i] = strata_fieldAt(c * u_coarseStride);
}
