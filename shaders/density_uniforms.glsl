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

#define STRATA_TARGET_WARP 0.0f
#define STRATA_TARGET_DENSITY 1.0f

struct DensityUniforms {
    int preset;
    int pillarCount;
    int octaveCount;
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
    float reserved0;
    float reserved1;

    vec4 pillars[STRATA_MAX_PILLARS]; // x: world x, y: world z, z: strength
    vec4 octaves[STRATA_MAX_OCTAVES]; // x: frequency, y: amplitude, z: noise volume, w: target
};

#endif
