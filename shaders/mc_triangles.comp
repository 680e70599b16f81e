#version 430 core
// Pass 3 of GPU marching cubes: each cell's case from its eight corners, then its triangles as indices of
// the vertices pass 2 put on the cell's edges, appended to the block's index range.
layout(local_size_x = 256) in;

#include "mc_common.glsl"

// core/MarchingCubesTables.h, packed by render/GpuTerrainMesher (one table set for the CPU and the GPU).
layout(std140, binding = 1) uniform MarchingCubesTables
{
    uvec4 u_case[256];       // xy: up to 16 edge numbers, 4 bits each (15: none); z: triangle count
    ivec4 u_cornerOffset[8];
    ivec4 u_cellEdge[12];    // xyz: offset of the edge's lower end point, w: axis
};
layout(std430, binding = 6) readonly buffer EdgeVertex
{
    uint u_edgeVertex[];
};
layout(std430, binding = 7) writeonly buffer Indices
{
    uint u_indices[];
};

void main()
{
    ivec3 c;
    int job;
    if (!strata_jobInvocation(u_cells, c, job)) return;
    MarchJob j = u_jobs[job];
    ivec3 g = j.firstPoint.xyz + c;
    uint cubeCase = 0u;
    for (int k = 0; k < 8; k++)
        if (strata_fieldAt(g + u_cornerOffset[k].xyz) > 0.0) cubeCase |= 1u << uint(k);
    uvec4 entry = u_case[cubeCase];
    uint n = entry.z * 3u;
    if (n == 0u) return;
    uint base = atomicAdd(u_counters[j.firstPoint.w * 4 + 1], n);
    if (base + n > j.pool.w) return; // counted; the host grows the range
    int points = u_cells + 1;
    for (uint k = 0u; k < n; k++) {
        uint word = k < 8u ? entry.x : entry.y;
        ivec4 e = u_cellEdge[(word >> ((k & 7u) * 4u)) & 15u];
        ivec3 q = c + e.xyz;
        uint edge = uint(((job * points + q.z) * points + q.y) * points + q.x) * 3u + uint(e.w);
        u_indices[j.pool.z + base + k] = u_edgeVertex[edge];
    }
}
