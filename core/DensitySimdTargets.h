#pragma once
// The entry points of the SIMD density, one table per instruction set (DensitySimdBaseline.cpp,
// DensitySimdAvx2.cpp compile the same DensitySimdProgram.h with different flags). Plain pointers and
// floats only cross this border: the per-target units share no inline function with the rest of core.

#include "GlslPrelude.h"

// The uniforms' struct without DensityUniforms.h, whose settings (Qt's JSON types) these units need not
// compile; the file's include guard keeps one definition where both are included.
namespace strata::glsl {
#include "density_uniforms.glsl"
} // namespace strata::glsl

namespace strata::simd {

// The noise volumes as rows of one channel, for the AVX2 unit's in-register lookups: row (z, y) of channel
// c of a volume holds texels x = 0..15 and then x = 0..kRowApron-1 again, so the kNoiseRowWindow texels
// from any x in [0, 16) lie in the row without a wrap. Built by DensitySimdKernel (noiseRowIndex says where).
inline constexpr int kNoiseRowWindow = 8;
inline constexpr int kNoiseRowStride = 16 + kNoiseRowWindow;
inline constexpr int kNoiseRowsPerVolume = 4 * 16 * 16; // channels x z x y
inline constexpr int noiseRowIndex(int channel, int z, int y)
{
    return ((channel * 16 + z) * 16 + y) * kNoiseRowStride;
}

struct DensityInputs {
    const glsl::DensityUniforms* uniforms;
    const float* noise[STRATA_NOISE_VOLUMES];     // each volume's RGBA texels (NoiseVolumes::texels)
    const float* noiseRows[STRATA_NOISE_VOLUMES]; // the same as rows (above); null where unused
};

struct DensityEntryPoints {
    // out[i] = density(x0 + dx * i, y, z) for i in [0, count), as GridGeometry::position computes x.
    void (*row)(const DensityInputs& in, float x0, float dx, float y, float z, int count, float* out);
    // out[i] = density(xyz[3i], xyz[3i + 1], xyz[3i + 2]) for i in [0, count).
    void (*points)(const DensityInputs& in, const float* xyz, int count, float* out);
};

extern const DensityEntryPoints kBaselineEntryPoints; // the build's own flags (x86-64-v2: two SSE halves)
#if defined(__x86_64__) || defined(_M_X64)
#define STRATA_SIMD_HAVE_AVX2_UNIT 1
extern const DensityEntryPoints kAvx2EntryPoints; // -mavx2 -mfma: one AVX register per eight lanes
#endif

} // namespace strata::simd
