#version 430 core
// The terrain mesh, from either mesher (render/TerrainVertex.h).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_ao;

uniform mat4 u_viewProjection;

out vec3 v_position;
out vec3 v_normal;
out float v_ao;

void main()
{
    v_position = a_position;
    v_normal = a_normal;
    v_ao = a_ao;
    gl_Position = u_viewProjection * vec4(a_position, 1.0);
}
