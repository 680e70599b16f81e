// The density function for GPU programs: its parameters as a std140 uniform block (binding 0) and the
// four noise volumes as one RGBA32F buffer texture (texture unit 15), both bound by render/GpuDensity, then
// the one density source shared with the CPU.
//
// The noise is filtered here rather than by a sampler3D: the same arithmetic as core/NoiseVolumes.cpp
// (GL_LINEAR + GL_REPEAT semantics), so CPU and GPU agree to float rounding on every driver (NVIDIA's
// texture units blend with 8-bit weights). Texels are fetched from a buffer texture, not a storage
// buffer: llvmpipe fetches a vec4 texel ~3x faster that way (a storage buffer load is a bounds-checked
// loop over the lanes there), and texelFetch is exact everywhere.
#include "density_uniforms.glsl"

layout(std140, binding = 0) uniform DensityBlock
{
    DensityUniforms u_density;
};

// STRATA_NOISE_VOLUMES volumes of 16^3 RGBA texels, x fastest.
layout(binding = 15) uniform samplerBuffer u_noiseTexels;

vec4 strata_noiseTexel(int base, int x, int y, int z)
{
    return texelFetch(u_noiseTexels, base + (z * 16 + y) * 16 + x);
}

vec4 strata_noise(int volume, vec3 p)
{
    vec3 u = p * 16.0 - 0.5;
    ivec3 f0 = ivec3(floor(u));
    vec3 t = u - vec3(f0);
    ivec3 i0 = f0 & 15;
    ivec3 i1 = (i0 + 1) & 15;
    int b = volume * 4096;
    vec4 c00 = mix(strata_noiseTexel(b, i0.x, i0.y, i0.z), strata_noiseTexel(b, i1.x, i0.y, i0.z), t.x);
    vec4 c10 = mix(strata_noiseTexel(b, i0.x, i1.y, i0.z), strata_noiseTexel(b, i1.x, i1.y, i0.z), t.x);
    vec4 c01 = mix(strata_noiseTexel(b, i0.x, i0.y, i1.z), strata_noiseTexel(b, i1.x, i0.y, i1.z), t.x);
    vec4 c11 = mix(strata_noiseTexel(b, i0.x, i1.y, i1.z), strata_noiseTexel(b, i1.x, i1.y, i1.z), t.x);
    return mix(mix(c00, c10, t.y), mix(c01, c11, t.y), t.z);
}

#include "density.glsl"
