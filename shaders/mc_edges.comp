#version 430 core
// Pass 2 of GPU marching cubes: find the block's crossed grid edges, number their vertices, and list them
// densely for pass 3. Listing first (GPU Gems 3 ch. 1 does the same) keeps the costly vertex work, the
// occlusion rays above all, on invocations that all have a vertex: a GPU wastes the idle lanes of a
// divergent warp, and llvmpipe runs masked-off code anyway.
layout(local_size_x = 256) in;

#include "mc_common.glsl"

layout(std430, binding = 6) writeonly buffer EdgeVertex
{
    uint u_edgeVertex[]; // per job, point and axis: the block's vertex on that edge (crossed edges only)
};

void listEdge(MarchJob j, int job, uint edge, ivec3 g, ivec3 e, float f0)
{
    if ((f0 > 0.0) == (strata_fieldAt(g + e) > 0.0)) return;
    uint v = atomicAdd(u_counters[j.firstPoint.w * 4 + 0], 1u);
    u_edgeVertex[edge] = v;
    if (v >= j.pool.y) return; // counted, not made: the host grows the range and runs the block again
    uint slot = atomicAdd(u_vertexListCount, 1u);
    u_vertexList[slot] = uvec4(uint(job), edge, v, 0u);
}

void main()
{
    ivec3 q;
    int job;
    if (!strata_jobInvocation(u_cells + 1, q, job)) return;
    MarchJob j = u_jobs[job];
    ivec3 g = j.firstPoint.xyz + q;
    int points = u_cells + 1;
    uint edge = uint(((job * points + q.z) * points + q.y) * points + q.x) * 3u;
    float f0 = strata_fieldAt(g);
    // An edge belongs to the block when it does not leave it.
    if (q.x < u_cells) listEdge(j, job, edge + 0u, g, ivec3(1, 0, 0), f0);
    if (q.y < u_cells) listEdge(j, job, edge + 1u, g, ivec3(0, 1, 0), f0);
    if (q.z < u_cells) listEdge(j, job, edge + 2u, g, ivec3(0, 0, 1), f0);
}
