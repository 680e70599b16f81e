#pragma once
// The progressive rebuild's coarse stage: the same project sampled at every `stride`-th grid point and
// made by the same mesher, so that an edit shows within a fraction of the full build's time (1/8 of the
// samples at stride 2). The full mesh replaces it when whole.

#include "Project.h"

namespace strata {

// Grids up to this many samples build in well under a second here: no coarse stage before them.
inline constexpr double kCoarseStageMaxSamples = 1.2e6;

// 1 (no coarse stage) for grids of at most kCoarseStageMaxSamples samples; else 2 or 4, the smallest
// that brings the coarse grid under it, keeping at least 4 voxels a block.
int coarseStride(const GridSettings& grid);
// `project` at `stride`: the same blocks and bounds with voxelsPerBlock / stride voxels a block; the
// occlusion's short range, in voxels, divided alike so that it reaches as far in world units.
Project coarseProject(const Project& project, int stride);

} // namespace strata
