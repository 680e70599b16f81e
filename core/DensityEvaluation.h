#pragma once
// Samples the density function on a grid, in parallel over z slices.

#include "DensityKernel.h"
#include "ScalarField.h"

namespace strata {

// Reuses out's buffer when it is large enough.
void evaluateDensity(const DensityKernel& density, const GridGeometry& geometry, ScalarField& out,
                     int threads = 0);

// Trilinear sample of a field at a world position; positions outside the grid fall back to `density`.
float sampleField(const ScalarField& field, const DensityKernel& density, glm::vec3 p);

} // namespace strata
