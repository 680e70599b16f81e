#version 430 core
// After pass 2: the work-group counts of the vertex and triangle passes, for glDispatchComputeIndirect.
layout(local_size_x = 1) in;

#include "mc_common.glsl"

void main()
{
    u_vertexDispatch = uvec3((u_vertexListCount + 63u) / 64u, 1u, 1u);
    u_cellDispatch = uvec3((u_cellListCount + 63u) / 64u, 1u, 1u);
}
