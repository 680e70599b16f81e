// The sky's colour by height of the direction (1 up, 0 horizon, -1 down), scene-linear: the terrain's
// ambient light, its fog, and the background behind it, so the three agree.
#ifndef STRATA_TERRAIN_SKY_GLSL
#define STRATA_TERRAIN_SKY_GLSL
vec3 strata_skyColour(float up)
{
    vec3 zenith = vec3(0.20, 0.32, 0.55), horizon = vec3(0.42, 0.48, 0.55), ground = vec3(0.10, 0.09, 0.08);
    return up >= 0.0 ? mix(horizon, zenith, up) : mix(horizon, ground, min(-up * 2.0, 1.0));
}
#endif
