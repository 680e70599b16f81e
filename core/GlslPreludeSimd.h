#pragma once
// The GLSL subset of shaders/density.glsl with eight samples in every value: the counterpart of
// GlslPrelude.h for the SIMD density (DensitySimdProgram.h). A GLSL `float` of the function becomes a
// vfloat (eight lanes), vec2/3/4 hold vfloats, and the built-ins work lane by lane. The parameters stay
// scalars (u_density is the scalar DensityUniforms), so every branch of density.glsl, which tests only
// parameters, stays a plain branch; a parameter meets a sample value through vfloat's broadcast.
//
// Same rule as SimdLanes.h: included only with STRATA_SIMD_NS defined, everything in that namespace.

#include "SimdMath.h"

#include <glm/vec4.hpp>

namespace strata::STRATA_SIMD_NS::glsl {

struct vfloat {
    f8 v;

    vfloat() = default;
    vfloat(float s)
        : v(broadcast(s))
    {
    } // a parameter or literal used as a sample value
    explicit vfloat(f8 lanes)
        : v(lanes)
    {
    }
    // density.glsl's int(o.z) reads a noise volume index out of a parameter vec4, which this prelude
    // holds broadcast like any vec4: every lane is the same value.
    explicit operator int() const { return int(v[0]); }

    friend vfloat operator+(vfloat a, vfloat b) { return vfloat(a.v + b.v); }
    friend vfloat operator-(vfloat a, vfloat b) { return vfloat(a.v - b.v); }
    friend vfloat operator*(vfloat a, vfloat b) { return vfloat(a.v * b.v); }
    friend vfloat operator/(vfloat a, vfloat b) { return vfloat(a.v / b.v); }
    friend vfloat operator-(vfloat a) { return vfloat(-a.v); }
    vfloat& operator+=(vfloat b) { return *this = *this + b; }
    vfloat& operator-=(vfloat b) { return *this = *this - b; }
    vfloat& operator*=(vfloat b) { return *this = *this * b; }
};

struct vec2 {
    vfloat x, y;

    vec2() = default;
    vec2(vfloat a, vfloat b)
        : x(a)
        , y(b)
    {
    }

    friend vec2 operator+(vec2 a, vec2 b) { return {a.x + b.x, a.y + b.y}; }
    friend vec2 operator-(vec2 a, vec2 b) { return {a.x - b.x, a.y - b.y}; }
    friend vec2 operator*(vec2 a, vfloat s) { return {a.x * s, a.y * s}; }
    friend vec2 operator*(vfloat s, vec2 a) { return {s * a.x, s * a.y}; }
};

struct vec4;

struct vec3 {
    vfloat x, y, z;

    vec3() = default;
    vec3(vfloat a, vfloat b, vfloat c)
        : x(a)
        , y(b)
        , z(c)
    {
    }
    explicit vec3(const vec4& v);
    explicit vec3(const glm::vec4& v)
        : x(v.x)
        , y(v.y)
        , z(v.z)
    {
    } // vec3(parameter vec4)

    friend vec3 operator+(vec3 a, vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    friend vec3 operator-(vec3 a, vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    friend vec3 operator*(vec3 a, vfloat s) { return {a.x * s, a.y * s, a.z * s}; }
    friend vec3 operator*(vfloat s, vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
    vec3& operator+=(vec3 b) { return *this = *this + b; }
};

struct vec4 {
    vfloat x, y, z, w;

    vec4() = default;
    vec4(vfloat a, vfloat b, vfloat c, vfloat d)
        : x(a)
        , y(b)
        , z(c)
        , w(d)
    {
    }
    vec4(const glm::vec4& v)
        : x(v.x)
        , y(v.y)
        , z(v.z)
        , w(v.w)
    {
    } // a parameter vec4, broadcast
};

inline vec3::vec3(const vec4& v)
    : x(v.x)
    , y(v.y)
    , z(v.z)
{
}

// The built-ins density.glsl uses.
inline vfloat dot(vec2 a, vec2 b)
{
    return a.x * b.x + a.y * b.y;
}
inline vfloat length(vec2 a)
{
    return vfloat(sqrtLanes(dot(a, a).v));
}
inline vfloat length(vec3 a)
{
    return vfloat(sqrtLanes((a.x * a.x + a.y * a.y + a.z * a.z).v));
}
inline vfloat clamp(vfloat x, float lo, float hi)
{
    return vfloat(minLanes(maxLanes(x.v, broadcast(lo)), broadcast(hi)));
}
inline vfloat sin(vfloat x)
{
    return vfloat(sinLanes(x.v));
}
inline vfloat cos(vfloat x)
{
    return vfloat(cosLanes(x.v));
}
inline vfloat pow(vfloat x, float y)
{
    return vfloat(powLanes(x.v, y));
}

} // namespace strata::STRATA_SIMD_NS::glsl
