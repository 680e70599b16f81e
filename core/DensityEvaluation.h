#pragma once
// Samples the density function on a grid, in parallel over z slices.

#include "DensityKernel.h"
#include "ParallelFor.h"
#include "ScalarField.h"

namespace strata {

// Reuses out's buffer when it is large enough. A cancelled evaluation leaves out incomplete.
void evaluateDensity(const DensityKernel& density, const GridGeometry& geometry, ScalarField& out,
                     int threads = 0, const CancelFlag* cancel = nullptr);

// Trilinear sample of a field at a world position. Positions beyond the grid read its nearest point on
// the grid's boundary, as a GL_CLAMP_TO_EDGE texture does.
float sampleField(const ScalarField& field, glm::vec3 p);

// Whether a world position lies in the grid's box (its sample points' span), in the arithmetic of
// sampleField and of the GPU's occlusion rays (shaders/mc_vertices.comp).
bool insideGrid(const GridGeometry& geometry, glm::vec3 p);

} // namespace strata
