#pragma once
// Per-vertex ambient occlusion by rays through the density, after GPU Gems 3 ch. 1 (Geiss): a fixed set of
// well-spread directions; along each, short-range samples close to the surface and long-range samples
// further out. A ray is blocked by the first solid sample (Geiss' saturate(density * -9999 + 1)); the
// vertex's openness is the fraction of rays that escape.
//
// Geiss takes long-range samples from the density function because a GPU block's texture holds only the
// block and a margin. The CPU has the whole volume sampled, so inside it both ranges read the sampled
// field (trilinear: exact at grid points, within the mesher's own resolution elsewhere) and only samples
// outside the volume evaluate the function; on the default project that is ~10x faster than evaluating
// the function for every long-range sample (docs/benchmarks.md).

#include "DensityKernel.h"
#include "Mesh.h"
#include "ParallelFor.h"
#include "ProjectSettings.h"
#include "ScalarField.h"

#include <vector>

namespace strata {

// n directions on the unit sphere by the Fibonacci lattice (well spread for any n, deterministic).
std::vector<glm::vec3> aoDirections(int n);

// Fills mesh.ao (one value per vertex, 1 = open) from the field the mesh was made from. A cancelled run
// leaves some values at 1.
void computeAmbientOcclusion(const ScalarField& field, const DensityKernel& density,
                             const AoSettings& settings, Mesh& mesh, int threads = 0,
                             const CancelFlag* cancel = nullptr);

} // namespace strata
