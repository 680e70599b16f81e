#version 430 core
// Pass 2 of GPU marching cubes, over the batch's sample points: number the block's crossed grid edges and
// list them for pass 3 (vertices), classify the cell at the point and list it, with its range of the
// block's indices reserved, for pass 4 (triangles). Dense lists (GPU Gems 3 ch. 1 does the same) keep the
// costly work on invocations that all have some: a GPU wastes the idle lanes of a divergent warp, and
// llvmpipe runs masked-off code anyway. One reservation per invocation for its edges, not one per edge:
// llvmpipe turns each atomic into a loop over the lanes.
layout(local_size_x = 256) in;

#include "mc_common.glsl"
#include "mc_tables.glsl"

layout(std430, binding = 6) writeonly buffer EdgeVertex
{
    uint u_edgeVertex[]; // per job, point and axis: the block's vertex on that edge (crossed edges only)
};

void main()
{
    ivec3 q;
    int job;
    if (!strata_jobInvocation(strata_cells + 1, q, job)) return;
    MarchJob j = u_jobs[job];
    ivec3 g = j.firstPoint.xyz + q;
    int points = strata_cells + 1;
    uint block = uint(j.firstPoint.w);

    // The corners of the cell at this point, in the tables' order; past the grid's last point (no cell
    // there) the fetches stay on the grid.
    float corner[8];
    uint cubeCase = 0u;
    for (int k = 0; k < 8; k++) {
        corner[k] = strata_fieldAt(min(g + u_cornerOffset[k].xyz, u_points - 1));
        cubeCase |= (corner[k] > 0.0 ? 1u : 0u) << uint(k);
    }

    // The edges from this point along +x, +y, +z (corners 1, 3, 4): the block's when they do not leave it.
    bool inside0 = corner[0] > 0.0;
    bvec3 crossed = bvec3(q.x < strata_cells && (corner[1] > 0.0) != inside0,
                          q.y < strata_cells && (corner[3] > 0.0) != inside0,
                          q.z < strata_cells && (corner[4] > 0.0) != inside0);
    uint count = uint(crossed.x) + uint(crossed.y) + uint(crossed.z);
    if (count > 0u) {
        uint v = atomicAdd(u_counters[block * 4u + 0u], count);
        // Vertices beyond the block's range are counted, not made: the host grows it and runs it again.
        uint listed = v < j.pool.y ? min(count, j.pool.y - v) : 0u;
        uint slot = listed > 0u ? atomicAdd(u_vertexListCount, listed) : 0u;
        uint edge = uint(((job * points + q.z) * points + q.y) * points + q.x) * 3u;
        uint k = 0u;
        for (uint axis = 0u; axis < 3u; axis++) {
            if (!crossed[axis]) continue;
            u_edgeVertex[edge + axis] = v + k;
            if (k < listed) u_vertexList[slot + k] = uvec4(uint(job), edge + axis, v + k, 0u);
            k++;
        }
    }

    // A cell with triangles reserves its indices here and is listed with where they go.
    uint n = u_case[cubeCase].z * 3u;
    if (all(lessThan(q, ivec3(strata_cells))) && n > 0u) {
        uint base = atomicAdd(u_counters[block * 4u + 1u], n);
        if (base + n <= j.pool.w) {
            uint slot = atomicAdd(u_cellListCount, 1u);
            u_cellList[slot] = uvec4(uint(job), uint((q.z * strata_cells + q.y) * strata_cells + q.x), cubeCase, base);
        }
    }
}
