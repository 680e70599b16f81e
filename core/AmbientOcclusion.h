#pragma once
// Per-vertex ambient occlusion by rays through the density, after GPU Gems 3 ch. 1 (Geiss): a fixed set of
// well-spread directions; along each, short-range samples of the sampled field close to the surface and
// long-range samples of the density function further out. A ray is blocked by the first solid sample
// (Geiss' saturate(density * -9999 + 1)); the vertex's openness is the fraction of rays that escape.

#include "DensityKernel.h"
#include "Mesh.h"
#include "ProjectSettings.h"
#include "ScalarField.h"

#include <vector>

namespace strata {

// n directions on the unit sphere by the Fibonacci lattice (well spread for any n, deterministic).
std::vector<glm::vec3> aoDirections(int n);

// Fills mesh.ao (one value per vertex, 1 = open) from the field the mesh was made from.
void computeAmbientOcclusion(const ScalarField& field, const DensityKernel& density, const AoSettings& settings,
                             Mesh& mesh, int threads = 0);

} // namespace strata
