#version 430 core
// A full-screen triangle for the sky gradient. u_ndcRect is the part of the whole image's NDC square
// this draw covers (xy: lower corner, zw: upper), so tiled renders join into one gradient.
uniform vec4 u_ndcRect;
out float v_height; // 0 at the bottom of the whole image, 1 at its top
void main()
{
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
    v_height = mix(u_ndcRect.y, u_ndcRect.w, p.y * 0.5 + 0.5) * 0.5 + 0.5;
    gl_Position = vec4(p, 0.0, 1.0);
}
