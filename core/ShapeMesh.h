#pragma once
// The material preview's shapes, with the tangent frame every tangent-space technique needs: per vertex a
// position, a normal, a tangent along +u and the sign of the bitangent (+v = sign * cross(n, t)), and uv.
// The tangents follow the uv parameterisation exactly (t = dP/du normalised), so a parallax shift in uv
// moves along the surface in the direction the shader assumes.

#include "ProjectSettings.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace strata {

struct ShapeVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec4 tangent; // xyz: unit tangent along +u; w: +1 or -1, the bitangent's handedness
    glm::vec2 uv;
};

struct ShapeMesh {
    std::vector<ShapeVertex> vertices;
    std::vector<uint32_t> indices; // triangles, counter-clockwise seen from outside
    // The uv rectangle the texture fills once per `tiling` (for silhouette clipping on the plane).
    glm::vec2 uvMax{1.0f, 1.0f};
};

// Each shape fits a sphere of radius ~1 about the origin, resting on y = 0 or centred there; `tiling`
// scales uv so that a texel covers about the same area on every shape.
ShapeMesh makeShape(MaterialShape shape, float tiling);

} // namespace strata
