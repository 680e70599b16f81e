#pragma once
// Analytic fields and mesh checks shared by the core tests.

#include "Mesh.h"
#include "ScalarField.h"

#include <functional>

namespace strata::test {

ScalarField sampleField(glm::ivec3 points, glm::vec3 lo, glm::vec3 hi,
                        const std::function<float(glm::vec3)>& f);

struct Topology {
    size_t boundaryEdges = 0;     // edges in one triangle only
    size_t nonManifoldEdges = 0;  // edges in three or more
    size_t inconsistentEdges = 0; // edges used twice in the same direction (flipped winding)
    long long eulerCharacteristic = 0;
    size_t degenerateTriangles = 0; // a repeated index
    size_t zeroAreaTriangles = 0;   // two vertices at the same place (distinct indices or not)
};
Topology topology(const Mesh& m);

// Triangles as sorted position triples, each rotated to start at its smallest vertex (winding kept):
// comparable between meshes whose vertex numbering differs.
std::vector<std::array<float, 9>> canonicalTriangles(const Mesh& m);

} // namespace strata::test
