#version 430 core
// A reduced-resolution frame, already through the view transform, up to the display: a Catmull-Rom
// bicubic filter in 9 bilinear taps (the two middle taps of each axis share one fetch placed between
// them by their weights; the image is sampled with linear filtering). Sharper than bilinear, so edges and
// text stay readable at half resolution; clamped, because the filter's negative lobes can overshoot.
in vec2 v_uv;
uniform sampler2D u_image;
out vec4 o_colour;
void main()
{
    vec2 size = vec2(textureSize(u_image, 0));
    vec2 p = v_uv * size - 0.5;
    vec2 base = floor(p);
    vec2 f = p - base;
    // The weights of the texels at base - 1, base, base + 1, base + 2.
    vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
    vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
    vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
    vec2 w3 = f * f * (-0.5 + 0.5 * f);
    vec2 w12 = w1 + w2;
    vec2 t0 = (base - 0.5) / size;
    vec2 t12 = (base + 0.5 + w2 / w12) / size;
    vec2 t3 = (base + 2.5) / size;
    vec3 c = vec3(0.0);
    c += (textureLod(u_image, vec2(t0.x, t0.y), 0.0).rgb * w0.x + textureLod(u_image, vec2(t12.x, t0.y), 0.0).rgb * w12.x +
          textureLod(u_image, vec2(t3.x, t0.y), 0.0).rgb * w3.x) * w0.y;
    c += (textureLod(u_image, vec2(t0.x, t12.y), 0.0).rgb * w0.x + textureLod(u_image, vec2(t12.x, t12.y), 0.0).rgb * w12.x +
          textureLod(u_image, vec2(t3.x, t12.y), 0.0).rgb * w3.x) * w12.y;
    c += (textureLod(u_image, vec2(t0.x, t3.y), 0.0).rgb * w0.x + textureLod(u_image, vec2(t12.x, t3.y), 0.0).rgb * w12.x +
          textureLod(u_image, vec2(t3.x, t3.y), 0.0).rgb * w3.x) * w3.y;
    o_colour = vec4(clamp(c, 0.0, 1.0), 1.0);
}
