// The SIMD density for the build's own instruction set (x86-64-v2 in the presets: SSE4.2, so each group
// of eight lanes is two SSE registers; the noise is gathered texel by texel and transposed). Runs wherever
// the rest of Strata runs.
#define STRATA_SIMD_NS simd_baseline
#define STRATA_SIMD_ENTRY_POINTS kBaselineEntryPoints
#include "DensitySimdProgram.h"
