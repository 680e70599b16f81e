#version 430 core
// Pass 4 of GPU marching cubes, over the cells pass 2 listed: each cell's triangles from core's tables, as
// indices of the vertices pass 2 numbered on the cell's edges, into the range pass 2 reserved.
layout(local_size_x = 64) in;

#include "mc_common.glsl"
#include "mc_tables.glsl"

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
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_cellListCount) return;
    uvec4 item = u_cellList[i]; // job, cell in the block, case, first index in the block's range
    int job = int(item.x);
    MarchJob j = u_jobs[job];
    int cell = int(item.y);
    ivec3 c = ivec3(cell % strata_cells, (cell / strata_cells) % strata_cells, cell / (strata_cells * strata_cells));
    uvec4 entry = u_case[item.z];
    uint n = entry.z * 3u;
    int points = strata_cells + 1;
    for (uint k = 0u; k < n; k++) {
        uint word = k < 8u ? entry.x : entry.y;
        ivec4 e = u_cellEdge[(word >> ((k & 7u) * 4u)) & 15u];
        ivec3 q = c + e.xyz;
        uint edge = uint(((job * points + q.z) * points + q.y) * points + q.x) * 3u + uint(e.w);
        u_indices[j.pool.z + item.w + k] = u_edgeVertex[edge];
    }
}
