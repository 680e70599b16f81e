#pragma once
// shaders/density.glsl compiled a second time, eight samples a call: the body of DensitySimdBaseline.cpp
// and DensitySimdAvx2.cpp, which define STRATA_SIMD_NS and STRATA_SIMD_ENTRY_POINTS (the table's name)
// and include this file once. The scalar DensityKernel stays the reference (tests/core/DensitySimdTest.cpp
// holds the two together).

#include "DensitySimdTargets.h"
#include "GlslPreludeSimd.h"

namespace strata::STRATA_SIMD_NS::glsl {

inline f8 mixLanes(f8 a, f8 b, f8 t)
{
    return a * (1.0f - t) + b * t; // glm::mix's formula, as the scalar NoiseVolumes::sample blends
}

// NoiseVolumes::sample for eight positions: GL_LINEAR with GL_REPEAT on a 16^3 RGBA volume, texel
// centres at (i + 0.5) / 16. A channel the caller never reads (density.glsl reads x of a detail octave,
// xyz of a warp octave) is dead code once this is inlined, and the compiler drops its loads.
inline vec4 sampleNoise(const float* texels, [[maybe_unused]] const float* rows, vec3 p)
{
    const f8 ux = p.x.v * 16.0f - 0.5f, uy = p.y.v * 16.0f - 0.5f, uz = p.z.v * 16.0f - 0.5f;
    const f8 fx = floorLanes(ux), fy = floorLanes(uy), fz = floorLanes(uz);
    const f8 tx = ux - fx, ty = uy - fy, tz = uz - fz;
    const i8 ix = toInt(fx), iy = toInt(fy), iz = toInt(fz); // unwrapped cell indices
#if defined(__AVX2__)
    // The common case of a grid row: the eight samples are neighbours, so they share one (y, z) cell and
    // their x cells lie within 3 of lane 0's. Then each (y, z) row of corners is one 8-texel window of a
    // channel row (DensityInputs::noiseRows), and each lane's two x corners are lookups in the register.
    // Same texels, same arithmetic as the general path below: the results are identical.
    const int bx = ix[0], by = iy[0], bz = iz[0];
    const i8 dx = ix - bx;
    if (!anyLane((((iy - by) | (iz - bz)) != 0) | (dx < -3) | (dx > 3))) {
        const int start = (bx - 3) & 15;
        const i8 ia = dx + 3, ib = dx + 4; // x0 and x1 in the window, 0..7
        const int y0 = by & 15, y1 = (by + 1) & 15, z0 = bz & 15, z1 = (bz + 1) & 15;
        auto trilinear = [&](int c) {
            auto row = [&](int z, int y) { return load8(rows + simd::noiseRowIndex(c, z, y) + start); };
            const f8 r00 = row(z0, y0), r10 = row(z0, y1), r01 = row(z1, y0), r11 = row(z1, y1);
            const f8 c00 = mixLanes(permute(r00, ia), permute(r00, ib), tx);
            const f8 c10 = mixLanes(permute(r10, ia), permute(r10, ib), tx);
            const f8 c01 = mixLanes(permute(r01, ia), permute(r01, ib), tx);
            const f8 c11 = mixLanes(permute(r11, ia), permute(r11, ib), tx);
            return vfloat(mixLanes(mixLanes(c00, c10, ty), mixLanes(c01, c11, ty), tz));
        };
        return {trilinear(0), trilinear(1), trilinear(2), trilinear(3)};
    }
#endif
    // Any eight positions: each lane's eight corner texels, loaded whole and transposed to channels.
    // Wrap by masking (two's complement: -1 & 15 == 15), then float offsets of ((z * 16 + y) * 16 + x) * 4.
    const i8 x0 = ix & 15, y0 = iy & 15, z0 = iz & 15;
    const i8 ox0 = x0 << 2, ox1 = ((x0 + 1) & 15) << 2;
    const i8 oy0 = y0 << 6, oy1 = ((y0 + 1) & 15) << 6;
    const i8 oz0 = z0 << 10, oz1 = ((z0 + 1) & 15) << 10;
    const i8 r00 = oz0 + oy0, r10 = oz0 + oy1, r01 = oz1 + oy0, r11 = oz1 + oy1; // rows (y, z)
    const Texels a00 = gatherTexels(texels, r00 + ox0), b00 = gatherTexels(texels, r00 + ox1);
    const Texels a10 = gatherTexels(texels, r10 + ox0), b10 = gatherTexels(texels, r10 + ox1);
    const Texels a01 = gatherTexels(texels, r01 + ox0), b01 = gatherTexels(texels, r01 + ox1);
    const Texels a11 = gatherTexels(texels, r11 + ox0), b11 = gatherTexels(texels, r11 + ox1);
    auto trilinear = [&](f8 Texels::*c) {
        const f8 c00 = mixLanes(a00.*c, b00.*c, tx), c10 = mixLanes(a10.*c, b10.*c, tx);
        const f8 c01 = mixLanes(a01.*c, b01.*c, tx), c11 = mixLanes(a11.*c, b11.*c, tx);
        return vfloat(mixLanes(mixLanes(c00, c10, ty), mixLanes(c01, c11, ty), tz));
    };
    return {trilinear(&Texels::x), trilinear(&Texels::y), trilinear(&Texels::z), trilinear(&Texels::w)};
}

// density.glsl's functions become members, so they read u_density and strata_noise of this object, as in
// the scalar DensityKernel.cpp.
struct DensityProgram {
    ::strata::glsl::DensityUniforms u_density;
    const float* const* noise;
    const float* const* noiseRows;

    vec4 strata_noise(int volume, vec3 p) const { return sampleNoise(noise[volume], noiseRows[volume], p); }

// GLSL's `float` is a sample value: eight of them here. The macro covers the included function bodies
// only; the uniforms, declared before it, keep their scalar floats.
#ifdef __clang__
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wkeyword-macro"
#endif
#define float vfloat
#include "density.glsl"
#undef float
#ifdef __clang__
#pragma clang diagnostic pop
#endif
};

inline void storeLanes(f8 values, int lanes, float* out)
{
    for (int l = 0; l < lanes; ++l) out[l] = values[l];
}

// flatten: the whole density (noise, sin, cos, pow) is inlined into the loop, so values stay in registers
// and the channels nobody reads are dropped.
__attribute__((flatten)) void densityRow(const simd::DensityInputs& in, float x0, float dx, float y, float z,
                                         int count, float* out)
{
    DensityProgram program{*in.uniforms, in.noise, in.noiseRows}; // not const: nor are density.glsl's members
    const f8 lane = {0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f};
    for (int i = 0; i < count; i += 8) {
        const vec3 p(vfloat(x0 + dx * (lane + float(i))), vfloat(y), vfloat(z));
        storeLanes(program.strata_density(p).v, count - i < 8 ? count - i : 8, out + i);
    }
}

__attribute__((flatten)) void densityPoints(const simd::DensityInputs& in, const float* xyz, int count,
                                            float* out)
{
    DensityProgram program{*in.uniforms, in.noise, in.noiseRows}; // not const: nor are density.glsl's members
    for (int i = 0; i < count; i += 8) {
        const int lanes = count - i < 8 ? count - i : 8;
        f8 x, y, z;
        for (int l = 0; l < 8; ++l) { // a short last group repeats its last point
            const float* p = xyz + 3 * (i + (l < lanes ? l : lanes - 1));
            x[l] = p[0];
            y[l] = p[1];
            z[l] = p[2];
        }
        storeLanes(program.strata_density(vec3(vfloat(x), vfloat(y), vfloat(z))).v, lanes, out + i);
    }
}

} // namespace strata::STRATA_SIMD_NS::glsl

namespace strata::simd {
extern const DensityEntryPoints STRATA_SIMD_ENTRY_POINTS; // external linkage (as DensitySimdTargets.h says)
const DensityEntryPoints STRATA_SIMD_ENTRY_POINTS = {&STRATA_SIMD_NS::glsl::densityRow,
                                                     &STRATA_SIMD_NS::glsl::densityPoints};
} // namespace strata::simd
