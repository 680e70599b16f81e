#version 430 core
// Simple lighting for the foundation's preview: a sun (Lambert), a sky/ground hemisphere ambient scaled
// by the vertex AO, a rock colour that turns mossy on upward faces, light distance fog. Writes
// scene-linear colour into the HDR target; display.frag applies the view transform. Debug views write
// the values to show as they are (display.frag passes them through, like a Raw view).

in vec3 v_position;
in vec3 v_normal;
in float v_ao;

uniform vec3 u_eye;
uniform vec3 u_sunDirection; // towards the sun
uniform vec3 u_sunColour;    // colour * intensity
uniform int u_debugView;     // 0 shaded, 1 normals, 2 ambient occlusion
uniform float u_fogDensity;

out vec4 o_colour;

const vec3 kSkyColour = vec3(0.55, 0.68, 0.85);
const vec3 kGroundColour = vec3(0.22, 0.19, 0.16);

void main()
{
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    if (u_debugView == 1) {
        o_colour = vec4(n * 0.5 + 0.5, 1.0);
        return;
    }
    if (u_debugView == 2) {
        o_colour = vec4(vec3(v_ao), 1.0);
        return;
    }
    vec3 rock = vec3(0.40, 0.33, 0.26);
    vec3 moss = vec3(0.20, 0.30, 0.10);
    vec3 albedo = mix(rock, moss, smoothstep(0.6, 0.9, n.y));
    float sun = max(dot(n, normalize(u_sunDirection)), 0.0);
    // Wrapped sky light: the hemisphere towards the sky is bright, the ground bounce dim.
    vec3 ambient = mix(kGroundColour, kSkyColour, n.y * 0.5 + 0.5) * 0.45;
    // AO darkens the sky light fully and the sun partly (it stands in for the missing shadows).
    vec3 lit = albedo * (u_sunColour * sun * mix(0.5, 1.0, v_ao) + ambient * v_ao * v_ao);
    float fog = 1.0 - exp(-u_fogDensity * length(v_position - u_eye));
    lit = mix(lit, kSkyColour * 0.35, fog);
    o_colour = vec4(lit, 1.0);
}
