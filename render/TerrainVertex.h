#pragma once
// The terrain's vertex as every terrain buffer holds it, whichever mesher made it: two vec4s, the layout
// shaders/mc_vertices.comp writes (std430) and shaders/terrain.vert reads.

#include <epoxy/gl.h>

namespace strata::render {

struct TerrainVertex {
    float position[3];
    float ao; // 1 = open sky
    float normal[3];
    float unused;
};
static_assert(sizeof(TerrainVertex) == 32);

// Attribute 0 position, 1 normal, 2 ao, all from vertex buffer binding 0 (glBindVertexBuffer).
inline void configureTerrainVertexArray(GLuint vao)
{
    glBindVertexArray(vao);
    glEnableVertexAttribArray(0);
    glVertexAttribFormat(0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexAttribBinding(0, 0);
    glEnableVertexAttribArray(1);
    glVertexAttribFormat(1, 3, GL_FLOAT, GL_FALSE, 16);
    glVertexAttribBinding(1, 0);
    glEnableVertexAttribArray(2);
    glVertexAttribFormat(2, 1, GL_FLOAT, GL_FALSE, 12);
    glVertexAttribBinding(2, 0);
    glBindVertexArray(0);
}

} // namespace strata::render
