#pragma once
// An indexed triangle mesh with shared vertices, as the marching-cubes mesher emits it.

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace strata {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; // unit, pointing out of the solid (minus the density gradient)
    std::vector<float> ao;          // per vertex, 1 = open sky, 0 = fully occluded; empty until computed
    std::vector<uint32_t> indices;  // triangles, counter-clockwise seen from outside

    size_t vertexCount() const { return positions.size(); }
    size_t triangleCount() const { return indices.size() / 3; }
    bool empty() const { return indices.empty(); }
    // Empties the mesh but keeps its buffers, so a rebuild touches no fresh pages.
    void clear()
    {
        positions.clear();
        normals.clear();
        ao.clear();
        indices.clear();
    }
};

} // namespace strata
