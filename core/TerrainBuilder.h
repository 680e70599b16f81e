#pragma once
// From a project to its terrain mesh on the CPU: density on the grid, marching cubes, ambient occlusion.
// Keeps its buffers between builds (the GUI rebuilds on every edit).

#include "DensityKernel.h"
#include "MarchingCubesMesher.h"
#include "Mesh.h"
#include "Project.h"
#include "ScalarField.h"

namespace strata {

struct TerrainBuildStats {
    double densityMs = 0;
    double meshMs = 0;
    double aoMs = 0;
    size_t voxels = 0;
    size_t blocks = 0;
    double totalMs() const { return densityMs + meshMs + aoMs; }
};

class TerrainBuilder {
public:
    TerrainBuildStats build(const Project& project, Mesh& out, int threads = 0);
    const ScalarField& field() const { return field_; }

private:
    ScalarField field_;
    MarchingCubesMesher mesher_;
};

} // namespace strata
