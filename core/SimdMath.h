#pragma once
// sin, cos and pow on eight lanes, for the SIMD density (GlslPreludeSimd.h). Not libm's correctly
// rounded results: a few units in the last place, which is what GLSL promises too (the GPU's sin and cos
// are coarser still). Accuracy, measured against libm over the density's arguments, is in
// tests/core/DensitySimdTest.cpp.
//
// sin/cos: Cody & Waite's range reduction (Cody and Waite, "Software Manual for the Elementary Functions",
// 1980): x = j * pi/2 + r with pi/2 split in three parts so j * part is exact for |j| < 2^11 or so, then
// minimax polynomials on |r| <= pi/4 (the single-precision coefficients of Moshier's Cephes sinf/cosf),
// chosen and signed by the quadrant j mod 4. Arguments here are a height times a twist or a frequency,
// |x| < 10^4, well inside the reduction's exact range.
//
// pow(x, y) for x > 0: 2^(y * log2 x). log2 by the exponent and the atanh series of the mantissa
// m in [sqrt(1/2), sqrt(2)): ln m = 2 (s + s^3/3 + s^5/5 + ...), s = (m - 1) / (m + 1), |s| <= 0.172, so
// five terms leave 2e-9. 2^f for f in [-1/2, 1/2] by its Taylor series to f^7 (error below 2e-9), scaled
// by 2^n through the exponent bits.

#include "SimdLanes.h"

namespace strata::STRATA_SIMD_NS {

inline f8 polySin(f8 r, f8 r2)
{
    return r + r * r2 * (-1.6666654611e-1f + r2 * (8.3321608736e-3f + r2 * -1.9515295891e-4f));
}

inline f8 polyCos(f8 r2)
{
    return 1.0f - 0.5f * r2 +
           r2 * r2 * (4.166664568298827e-2f + r2 * (-1.388731625493765e-3f + r2 * 2.443315711809948e-5f));
}

struct Quadrant {
    f8 r; // x - j * pi/2, |r| <= pi/4
    i8 j; // the quadrant, mod 4 when used
};

inline Quadrant reduceQuadrant(f8 x)
{
    const f8 j = roundLanes(x * 0.63661977236758134f); // 2/pi
    // pi/2 = 1.5703125 + 4.837512969970703125e-4 + 7.54978995489188216e-8: the first two parts have few
    // mantissa bits, so j * part is exact and the subtractions lose nothing.
    f8 r = x - j * 1.5703125f;
    r = r - j * 4.837512969970703125e-4f;
    r = r - j * 7.54978995489188216e-8f;
    return {r, toInt(j)};
}

// sin(x) = (s, c, -s, -c) and cos(x) = (c, -s, -c, s) for quadrant 0..3, s and c the polynomials of r.
inline f8 sinLanes(f8 x)
{
    const Quadrant q = reduceQuadrant(x);
    const f8 r2 = q.r * q.r;
    const f8 s = polySin(q.r, r2), c = polyCos(r2);
    const f8 v = select(bitMask(q.j, 0), c, s);
    return select(bitMask(q.j, 1), -v, v);
}

inline f8 cosLanes(f8 x)
{
    const Quadrant q = reduceQuadrant(x);
    const f8 r2 = q.r * q.r;
    const f8 s = polySin(q.r, r2), c = polyCos(r2);
    const f8 v = select(bitMask(q.j, 0), -s, c);
    return select(bitMask(q.j, 1), -v, v);
}

// log2 x for normal, positive x (the density passes a distance plus its epsilon).
inline f8 log2Lanes(f8 x)
{
    const i8 bits = i8(x);
    // Split x = m * 2^e with m in [sqrt(1/2), sqrt(2)): bias the exponent by the mantissa of sqrt(1/2).
    const i8 shifted = bits - 0x3f3504f3;
    const i8 e = shifted >> 23;
    const f8 m = f8((shifted & 0x007fffff) + 0x3f3504f3);
    const f8 s = (m - 1.0f) / (m + 1.0f);
    const f8 s2 = s * s;
    const f8 lnm =
        2.0f * s * (1.0f + s2 * (1.0f / 3.0f + s2 * (1.0f / 5.0f + s2 * (1.0f / 7.0f + s2 * (1.0f / 9.0f)))));
    return toFloat(e) + lnm * 1.4426950408889634f; // 1/ln 2
}

inline f8 exp2Lanes(f8 t)
{
    t = minLanes(maxLanes(t, broadcast(-126.0f)), broadcast(127.0f)); // normal results, no overflow
    const f8 n = roundLanes(t);
    const f8 g = (t - n) * 0.69314718055994531f; // 2^f = e^(f ln 2)
    const f8 p =
        1.0f + g * (1.0f + g * (1.0f / 2.0f +
                                g * (1.0f / 6.0f +
                                     g * (1.0f / 24.0f + g * (1.0f / 120.0f +
                                                              g * (1.0f / 720.0f + g * (1.0f / 5040.0f)))))));
    return f8(i8(p) + (toInt(n) << 23));
}

inline f8 powLanes(f8 x, float y)
{
    return exp2Lanes(y * log2Lanes(x));
}

} // namespace strata::STRATA_SIMD_NS
