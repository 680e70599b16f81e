#pragma once
// The first CPU occlusion (until issue 12), kept as the reference the faster computeAmbientOcclusion is
// measured against: one ray at a time, one trilinear sample of the field per step, in the order of the
// GPU Gems 3 chapter. Same model, same arithmetic per sample (core/AmbientOcclusion.h describes the
// model); tests/core/AmbientOcclusionTest.cpp compares the two on the default project and
// BM_AmbientOcclusionDefaultProjectReference times it beside the new one. Not for production use.

#include "AmbientOcclusion.h"

namespace strata {

void computeAmbientOcclusionReference(const ScalarField& field, const AoSettings& settings, Mesh& mesh,
                                      int threads = 0, const CancelFlag* cancel = nullptr);

} // namespace strata
