// The SIMD density for AVX2 + FMA (Haswell, 2013, and Zen on): one 256-bit register per group of eight
// lanes, and the noise of neighbouring samples looked up in registers (vpermps) instead of gathered. Built
// with -mavx2 -mfma (core/CMakeLists.txt) and only called after DensitySimdKernel checked the CPU, so it must
// share no inline function with other units: everything it compiles lives in namespace simd_avx2 (see
// SimdLanes.h).
#define STRATA_SIMD_NS simd_avx2
#define STRATA_SIMD_ENTRY_POINTS kAvx2EntryPoints
#include "DensitySimdProgram.h"
