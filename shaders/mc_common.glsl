// Shared by the GPU marching-cubes passes (render/GpuTerrainMesher): a batch of blocks over the volume's
// density samples (one buffer for the whole grid, so blocks read their neighbours' samples for gradients
// and occlusion rays as the CPU does), each block with its own range of the vertex and index pools.

struct MarchJob {
    ivec4 firstPoint; // xyz: grid index of the block's first sample point; w: the block's number
    uvec4 pool;       // x: first vertex, y: vertex capacity, z: first index, w: index capacity
};

layout(std430, binding = 1) readonly buffer Jobs
{
    MarchJob u_jobs[];
};

// Per block: vertices made, indices made (beyond the capacity they are counted, not written, so the
// host can grow the range and run the block again).
layout(std430, binding = 2) buffer Counters
{
    uint u_counters[];
};

// The batch's vertices to make (pass 2 lists them, pass 3 makes them): job, edge, vertex number.
layout(std430, binding = 4) buffer VertexList
{
    uint u_vertexListCount;
    uvec3 u_vertexDispatch; // work groups of the vertex pass (glDispatchComputeIndirect reads them)
    uvec4 u_vertexList[];
};

// The batch's cells with triangles (pass 2 lists them, pass 4 makes their triangles): job, cell in the
// block, case, first index in the block's range.
layout(std430, binding = 0) buffer CellList
{
    uint u_cellListCount;
    uvec3 u_cellDispatch; // work groups of the triangle pass
    uvec4 u_cellList[];
};

// The grid's samples, x fastest (core's ScalarField layout), written by the density pass as a storage
// buffer. With STRATA_FIELD_TEXELS 1 (render/GpuTerrainMesher: on llvmpipe) the others read them through
// an R32F buffer texture over the same buffer (texture unit 14), ~2x faster than a storage buffer load
// there (a bounds-checked loop over the lanes); elsewhere from the storage buffer, which holds grids
// larger than a buffer texture may (2^27 texels on NVIDIA).
layout(std430, binding = 3) buffer Field
{
    float u_field[];
};
#if STRATA_FIELD_TEXELS
layout(binding = 14) uniform samplerBuffer u_fieldTexels;
#endif

uniform ivec3 u_points;       // grid sample points per axis
uniform vec3 u_gridOrigin;
uniform vec3 u_gridSpacing;
// Cells per block side, a constant: programs are built for the project's blocks (STRATA_CELLS, defined by
// render/GpuTerrainMesher), so index arithmetic divides by constants (multiplies; llvmpipe divides by a
// variable one lane at a time).
const int strata_cells = STRATA_CELLS;

float strata_fieldAt(ivec3 g)
{
#if STRATA_FIELD_TEXELS
    return texelFetch(u_fieldTexels, (g.z * u_points.y + g.y) * u_points.x + g.x).x;
#else
    return u_field[(g.z * u_points.y + g.y) * u_points.x + g.x];
#endif
}

// This invocation's block-local coordinate and job, for a one-dimensional dispatch over extent^3 items per
// job (no idle invocations but the last group's: llvmpipe runs masked-off lanes at full cost); false past
// the batch's end.
uniform int u_jobCount;

bool strata_jobInvocation(int extent, out ivec3 local, out int job)
{
    int i = int(gl_GlobalInvocationID.x);
    int perJob = extent * extent * extent;
    job = i / perJob;
    int r = i - job * perJob;
    local = ivec3(r % extent, (r / extent) % extent, r / (extent * extent));
    return job < u_jobCount;
}
