#version 430 core
// Between passes 2 and 3: the work-group count of the vertex pass, for glDispatchComputeIndirect.
layout(local_size_x = 1) in;

#include "mc_common.glsl"

void main()
{
    u_vertexDispatch = uvec3((u_vertexListCount + 63u) / 64u, 1u, 1u);
}
