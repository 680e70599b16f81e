// The density function of Strata: one source for the CPU (core/DensityKernel.cpp includes this file
// inside a C++ class through a GLM prelude) and the GPU (shaders include it). Positive density is solid.
//
// Written in the common subset of GLSL 4.3 and C++20 with GLM: float literals carry an f suffix, no
// swizzles, no `in`/`out` qualifiers, no implicit int/float conversions. The includer provides
//   DensityUniforms u_density;                 the parameters (density_uniforms.glsl)
//   vec4 strata_noise(int volume, vec3 p);     a trilinear, wrapping sample of noise volume 0..3
//
// The cascades preset follows GPU Gems 3, ch. 1 (Geiss, "Generating Complex Procedural Terrains Using
// the GPU") as adapted in the seed report, section 2.4: pillars, a water channel, a strong negative outer
// edge, a helix that turns the field with height, and shelves.

// The preset and the loop counts, from the parameters unless the includer defines them as constants:
// GPU programs are built per project with them defined (render/GpuDensity's specialisation), so the
// compiler unrolls the loops, reads their parameters at constant offsets and drops the other presets'
// code, which llvmpipe would otherwise run on every sample, masked.
#ifndef STRATA_PRESET
#define STRATA_PRESET u_density.preset
#endif
#ifndef STRATA_PILLAR_COUNT
#define STRATA_PILLAR_COUNT u_density.pillarCount
#endif
#ifndef STRATA_OCTAVE_COUNT
#define STRATA_OCTAVE_COUNT u_density.octaveCount
#endif
#ifndef STRATA_WARP_OCTAVE_COUNT
#define STRATA_WARP_OCTAVE_COUNT u_density.warpOctaveCount
#endif

vec3 strata_warp(vec3 p)
{
    vec3 q = p;
    for (int i = 0; i < STRATA_WARP_OCTAVE_COUNT; i++) {
        vec4 o = u_density.octaves[i];
        q += o.y * vec3(strata_noise(int(o.z), p * o.x));
    }
    return q;
}

float strata_detail(vec3 q)
{
    float f = 0.0f;
    for (int i = STRATA_WARP_OCTAVE_COUNT; i < STRATA_OCTAVE_COUNT; i++) {
        vec4 o = u_density.octaves[i];
        f += o.y * strata_noise(int(o.z), q * o.x).x;
    }
    return f;
}

float strata_sphere(vec3 q)
{
    vec3 c = vec3(u_density.centreRadius);
    return u_density.centreRadius.w - length(q - c);
}

float strata_torus(vec3 q)
{
    vec3 d = q - vec3(u_density.centreRadius);
    float ring = length(vec2(d.x, d.z)) - u_density.majorRadius;
    return u_density.minorRadius - length(vec2(ring, d.y));
}

float strata_cascades(vec3 q)
{
    vec2 h = vec2(q.x, q.z);
    float v = q.y;
    float e = u_density.epsilon;
    float f = 0.0f;
    for (int k = 0; k < STRATA_PILLAR_COUNT; k++) {
        vec4 pillar = u_density.pillars[k];
        f += pillar.z * (1.0f / (length(h - vec2(pillar.x, pillar.y)) + e) - 1.0f);
    }
    float r = length(h) + e;
    f -= u_density.channel * (1.0f / r - 3.0f);
    // The default exponent 3 as two multiplies: pow() is the costliest call of the function on the CPU.
    float edgeTerm = u_density.edgeExponent == 3.0f ? r * r * r : pow(r, u_density.edgeExponent);
    f -= u_density.edge * edgeTerm;
    float turn = v * u_density.helixTwist;
    f += dot(vec2(cos(turn), u_density.helixRatio * sin(turn)), h);
    f += u_density.shelf * cos(v * u_density.shelfFrequency);
    return f;
}

float strata_terrain(vec3 q)
{
    return (u_density.groundHeight - q.y) * u_density.groundStrength;
}

float strata_density(vec3 p)
{
    vec3 q = strata_warp(p);
    float f;
    if (STRATA_PRESET == STRATA_PRESET_SPHERE) {
        f = strata_sphere(q);
    } else if (STRATA_PRESET == STRATA_PRESET_TORUS) {
        f = strata_torus(q);
    } else if (STRATA_PRESET == STRATA_PRESET_CASCADES) {
        f = strata_cascades(q);
    } else {
        f = strata_terrain(q);
    }
    f += strata_detail(q);
    if (u_density.floorEnabled != 0) {
        // Geiss' hard floor: a ramp over a third of a unit below the floor height, on the unwarped
        // height so the floor stays flat.
        f += u_density.floorStrength * clamp((u_density.floorHeight - p.y) * 3.0f, 0.0f, 1.0f);
    }
    return f;
}
