#version 430 core
// Test probe (tests/render/ParallaxParityTest.cpp): runs parallax.glsl on inputs read per pixel and writes
// what it finds to a float target, for comparison with the CPU reference (core/ParallaxReference.h).
// Inputs: u_inputsA (uv.x, uv.y, view.x, view.y), u_inputsB (view.z, light.x, light.y, light.z).
// Output: (shifted uv, depth, shadow).
#include "parallax.glsl"

layout(binding = 0) uniform sampler2D u_heightMap;
layout(binding = 1) uniform sampler2D u_inputsA;
layout(binding = 2) uniform sampler2D u_inputsB;
uniform int u_technique;
uniform float u_heightFactor;
uniform int u_minLayers;
uniform int u_maxLayers;

layout(location = 0) out vec4 o_result;

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 a = texelFetch(u_inputsA, pixel, 0), b = texelFetch(u_inputsB, pixel, 0);
    vec3 view = vec3(a.zw, b.x), light = b.yzw;
    // Level 0 everywhere: no derivatives, as the reference samples.
    vec2 zero = vec2(0.0);
    float depth;
    vec2 uv = strata_parallaxUv(u_technique, u_heightMap, a.xy, zero, zero, view, u_heightFactor, u_minLayers,
                                u_maxLayers, depth);
    float shadow = strata_parallaxShadow(u_heightMap, uv, zero, zero, light, depth, u_heightFactor, u_minLayers,
                                         u_maxLayers);
    o_result = vec4(uv, depth, shadow);
}
