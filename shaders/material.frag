#version 430 core
// The material preview: one texture set on a shape, shaded with one technique of parallax.glsl in the
// shape's tangent frame (TBN from the interpolated normal and tangent, Gram-Schmidt re-orthogonalised),
// lit by the project's sun and sky. Scene-linear out.
#include "parallax.glsl"
#include "terrain_sky.glsl"

in vec3 v_position;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv;

uniform vec3 u_eye;
uniform vec3 u_sunDirection; // towards the sun
uniform vec3 u_sunColour;    // colour * intensity
uniform float u_skyIntensity;
uniform int u_technique;
uniform float u_heightFactor;
uniform int u_minLayers;
uniform int u_maxLayers;
uniform bool u_clipSilhouette; // the plane: discard where the shifted uv leaves the texture
uniform vec2 u_uvMax;

layout(binding = 0) uniform sampler2D u_albedo;
layout(binding = 1) uniform sampler2D u_normalMap;
layout(binding = 2) uniform sampler2D u_heightMap;

out vec4 o_colour;

void main()
{
    vec3 n = normalize(v_normal);
    vec3 t = normalize(v_tangent.xyz - n * dot(n, v_tangent.xyz));
    vec3 b = cross(n, t) * v_tangent.w;
    if (!gl_FrontFacing) n = -n; // the plane seen from below
    mat3 tbn = mat3(t, b, n);    // tangent space -> world
    vec3 toEye = normalize(u_eye - v_position);
    vec3 toSun = normalize(u_sunDirection);
    // Derivatives of the unshifted uv, taken in uniform control flow, for every lookup.
    vec2 dx = dFdx(v_uv), dy = dFdy(v_uv);

    float depth;
    vec2 uv = strata_parallaxUv(u_technique, u_heightMap, v_uv, dx, dy, toEye * tbn, u_heightFactor, u_minLayers,
                                u_maxLayers, depth);
    if (u_clipSilhouette && (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, u_uvMax)))) discard;

    vec3 albedo = textureGrad(u_albedo, uv, dx, dy).rgb;
    vec3 normal = n;
    if (u_technique >= STRATA_TECHNIQUE_NORMAL)
        normal = normalize(tbn * (textureGrad(u_normalMap, uv, dx, dy).xyz * 2.0 - 1.0));
    float shadow = 1.0;
    if (u_technique == STRATA_TECHNIQUE_OCCLUSION_SHADOWED)
        shadow = strata_parallaxShadow(u_heightMap, uv, dx, dy, toSun * tbn, depth, u_heightFactor, u_minLayers,
                                       u_maxLayers);
    // The geometric normal also gates the sun: a normal map cannot light a face turned away from it.
    float sun = max(dot(normal, toSun), 0.0) * smoothstep(-0.05, 0.1, dot(n, toSun)) * shadow;
    vec3 halfway = normalize(toSun + toEye);
    float specular = pow(max(dot(normal, halfway), 0.0), 48.0) * 0.08 * sun;
    vec3 sky = strata_skyColour(normal.y) * u_skyIntensity;
    o_colour = vec4(albedo * (u_sunColour * sun + sky) + u_sunColour * specular, 1.0);
}
