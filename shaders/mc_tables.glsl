// core/MarchingCubesTables.h, packed by render/GpuTerrainMesher (one table set for the CPU and the GPU).
layout(std140, binding = 1) uniform MarchingCubesTables
{
    uvec4 u_case[256];       // xy: up to 16 edge numbers, 4 bits each (15: none); z: triangle count
    ivec4 u_cornerOffset[8];
    ivec4 u_cellEdge[12];    // xyz: offset of the edge's lower end point, w: axis
};
