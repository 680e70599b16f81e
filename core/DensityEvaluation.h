#pragma once
// Samples the density function on a grid, in parallel over z slices.

#include "DensityKernel.h"
#include "ParallelFor.h"
#include "ScalarField.h"

namespace strata {

// Reuses out's buffer when it is large enough. A cancelled evaluation leaves out incomplete.
void evaluateDensity(const DensityKernel& density, const GridGeometry& geometry, ScalarField& out,
                     int threads = 0, const CancelFlag* cancel = nullptr);

// Trilinear sample of a field at a world position; positions outside the grid fall back to `density`.
float sampleField(const ScalarField& field, const DensityKernel& density, glm::vec3 p);

} // namespace strata
