#pragma once
// Eight float lanes and the few operations on them that need the instruction set: the layer under the
// SIMD GLSL prelude (GlslPreludeSimd.h). Arithmetic is GCC/Clang vector extensions, which the compiler
// maps to one AVX register or two SSE registers; min, max, sqrt, floor, round, the texel gather and the
// in-register lookup use intrinsics where the target has them.
//
// Included only by the translation units that compile the density per instruction set
// (DensitySimdBaseline.cpp, DensitySimdAvx2.cpp), each of which defines STRATA_SIMD_NS first. Every name
// here lives in that namespace, so the AVX2 unit's inline functions can never be merged by the linker
// with the baseline unit's (same-named inline functions compiled with -mavx2 would otherwise run on
// machines without AVX2).

#ifndef STRATA_SIMD_NS
#error "define STRATA_SIMD_NS (the per-instruction-set namespace) before including SimdLanes.h"
#endif

#include <immintrin.h>

namespace strata::STRATA_SIMD_NS {

using f8 = float __attribute__((vector_size(32)));
using i8 = int __attribute__((vector_size(32)));

#if !defined(__AVX__)
using f4 = float __attribute__((vector_size(16)));
inline f4 lowHalf(f8 a)
{
    return __builtin_shufflevector(a, a, 0, 1, 2, 3);
}
inline f4 highHalf(f8 a)
{
    return __builtin_shufflevector(a, a, 4, 5, 6, 7);
}
inline f8 joinHalves(f4 lo, f4 hi)
{
    return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
}
#endif

inline f8 broadcast(float s)
{
    return f8{s, s, s, s, s, s, s, s};
}

inline i8 broadcastInt(int s)
{
    return i8{s, s, s, s, s, s, s, s};
}

// Lane-wise choice by a comparison's mask (all bits set or none), written with bit operations so it
// compiles alike under GCC and Clang. A cast between vector types of one size reinterprets the bits.
inline f8 select(i8 mask, f8 yes, f8 no)
{
    return f8((i8(yes) & mask) | (i8(no) & ~mask));
}

// min and max by instruction: a comparison of 32-byte vectors without AVX is lowered lane by lane.
inline f8 minLanes(f8 a, f8 b)
{
#if defined(__AVX__)
    return _mm256_min_ps(a, b);
#else
    return joinHalves(_mm_min_ps(lowHalf(a), lowHalf(b)), _mm_min_ps(highHalf(a), highHalf(b)));
#endif
}

inline f8 maxLanes(f8 a, f8 b)
{
#if defined(__AVX__)
    return _mm256_max_ps(a, b);
#else
    return joinHalves(_mm_max_ps(lowHalf(a), lowHalf(b)), _mm_max_ps(highHalf(a), highHalf(b)));
#endif
}

// All bits set in lanes where bit `bit` of v is set, by arithmetic (no comparison, see minLanes).
inline i8 bitMask(i8 v, int bit)
{
    return -((v >> bit) & 1);
}

inline f8 sqrtLanes(f8 a)
{
#if defined(__AVX__)
    return _mm256_sqrt_ps(a);
#else
    return joinHalves(_mm_sqrt_ps(lowHalf(a)), _mm_sqrt_ps(highHalf(a)));
#endif
}

inline f8 floorLanes(f8 a)
{
#if defined(__AVX__)
    return _mm256_floor_ps(a);
#elif defined(__SSE4_1__)
    return joinHalves(_mm_floor_ps(lowHalf(a)), _mm_floor_ps(highHalf(a)));
#else
    const f8 t = __builtin_convertvector(__builtin_convertvector(a, i8), f8);
    return select(t > a, t - 1.0f, t);
#endif
}

// Round to the nearest integer, ties to even (the rounding of the default floating-point environment).
inline f8 roundLanes(f8 a)
{
#if defined(__AVX__)
    return _mm256_round_ps(a, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
#elif defined(__SSE4_1__)
    return joinHalves(_mm_round_ps(lowHalf(a), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC),
                      _mm_round_ps(highHalf(a), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC));
#else
    return floorLanes(a + 0.5f);
#endif
}

inline i8 toInt(f8 a)
{
    return __builtin_convertvector(a, i8);
}

inline f8 toFloat(i8 a)
{
    return __builtin_convertvector(a, f8);
}

#if defined(__AVX2__)
// table[index[l]] for each lane, index in [0, 8): one in-register lookup (vpermps).
inline f8 permute(f8 table, i8 index)
{
    return _mm256_permutevar8x32_ps(table, __m256i(index));
}

inline f8 load8(const float* p)
{
    return _mm256_loadu_ps(p);
}

// Whether any lane's mask is set (one vmovmskps).
inline bool anyLane(i8 mask)
{
    return _mm256_movemask_ps(__m256(mask)) != 0;
}
#endif

// The four channels of a 16-byte texel per lane, texel l at base + index[l]: a gather done as eight
// 16-byte loads transposed to one vector per channel. Four vgatherdps (one per channel) fetch the same
// data element by element; on the Zen 4 this was measured on they were slower (docs/benchmarks.md).
struct Texels {
    f8 x, y, z, w;
};

inline Texels gatherTexels(const float* base, i8 index)
{
#if defined(__AVX__)
    auto lanes = [&](int lo, int hi) { // texel lo in the low half, texel hi in the high half
        return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(base + index[lo])),
                                    _mm_loadu_ps(base + index[hi]), 1);
    };
    const __m256 r0 = lanes(0, 4), r1 = lanes(1, 5), r2 = lanes(2, 6), r3 = lanes(3, 7);
    // Per 128-bit half: t0 = (x0 x1 y0 y1), t1 = (z0 z1 w0 w1), t2 = (x2 x3 y2 y3), t3 = (z2 z3 w2 w3).
    const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
    const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
    return {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xee), _mm256_shuffle_ps(t1, t3, 0x44),
            _mm256_shuffle_ps(t1, t3, 0xee)};
#else
    __m128 c[2][4]; // [half][channel]
    for (int h = 0; h < 2; ++h) {
        for (int l = 0; l < 4; ++l) c[h][l] = _mm_loadu_ps(base + index[4 * h + l]);
        _MM_TRANSPOSE4_PS(c[h][0], c[h][1], c[h][2], c[h][3]);
    }
    return {joinHalves(c[0][0], c[1][0]), joinHalves(c[0][1], c[1][1]), joinHalves(c[0][2], c[1][2]),
            joinHalves(c[0][3], c[1][3])};
#endif
}

} // namespace strata::STRATA_SIMD_NS
