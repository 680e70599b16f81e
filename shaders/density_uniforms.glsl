// The density model's parameters as the density function reads them.
// Shared verbatim by C++ (core/DensityUniforms.h, through a GLM prelude) and GLSL (a std140 uniform
// block), so the layout below is std140-compatible: four scalars or one vec4 per 16-byte row.
#ifndef STRATA_DENSITY_UNIFORMS_GLSL
#define STRATA_DENSITY_UNIFORMS_GLSL

#define STRATA_MAX_PILLARS 32
#define STRATA_MAX_OCTAVES 16
#define STRATA_NOISE_VOLUMES 4

#define STRATA_PRESET_SPHERE 0
#define STRATA_PRESET_TORUS 1
#define STRATA_PRESET_CASCADES 2
#define STRATA_PRESET_TERRAIN 3

struct DensityUniforms {
    int preset;
    int pillarCount;
    int octaveCount;     // octaves[0, warpOctaveCount) warp the position, the rest add detail
    int floorEnabled;

    vec4 centreRadius; // xyz: sphere/torus centre, w: sphere radius

    float majorRadius; // torus
    float minorRadius;
    float channel; // cascades
    float edge;

    float edgeExponent;
    float helixRatio;
    float helixTwist;
    float shelf;

    float shelfFrequency;
    float groundHeight; // terrain
    float groundStrength;
    float floorHeight; // hard floor, every preset

    float floorStrength;
    float epsilon; // added to every distance so no sample is infinite or NaN
    int warpOctaveCount;
    float reserved1;

    vec4 pillars[STRATA_MAX_PILLARS]; // x: world x, y: world z, z: strength
    // x: frequency, y: amplitude, z: noise volume; warp octaves first, each target in the project's order.
    // Two loops over ranges rather than one loop with a test of the target: llvmpipe runs both sides of
    // every if, so a test would sample every octave's noise twice.
    vec4 octaves[STRATA_MAX_OCTAVES];
};

#endif
