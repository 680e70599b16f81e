#include "ShapeMesh.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace strata {
namespace {

constexpr float kPi = glm::pi<float>();

// Texture repeats per world unit at tiling 1: the 2-unit plane shows the texture once.
constexpr float kRepeatsPerUnit = 0.5f;

// A grid of (nu+1) x (nv+1) vertices over the parameters (u, v) in [0,1]^2; `at` gives the position
// and the outward normal, uv is (u, v) * uvScale. The tangent is dP/du made orthogonal to the normal,
// so it matches the uv layout by construction; the handedness says whether dP/dv is +cross(n, t).
template <class Surface> void addPatch(ShapeMesh& m, int nu, int nv, glm::vec2 uvScale, Surface at)
{
    const auto base = uint32_t(m.vertices.size());
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
            const float u = float(i) / float(nu), v = float(j) / float(nv);
            glm::vec3 p, n, a, b, unused;
            at(u, v, p, n);
            constexpr float h = 1e-3f;
            // Off the poles, where dP/du vanishes: the neighbouring ring's direction is the limit.
            const float vu = std::clamp(v, 2 * h, 1 - 2 * h);
            at(std::max(u - h, 0.0f), vu, a, unused);
            at(std::min(u + h, 1.0f), vu, b, unused);
            const glm::vec3 du = b - a;
            at(u, std::max(v - h, 0.0f), a, unused);
            at(u, std::min(v + h, 1.0f), b, unused);
            const glm::vec3 dv = b - a;
            const glm::vec3 t = glm::normalize(du - n * glm::dot(n, du));
            const float handedness = glm::dot(glm::cross(n, t), dv) < 0.0f ? -1.0f : 1.0f;
            m.vertices.push_back({p, n, glm::vec4(t, handedness), glm::vec2(u, v) * uvScale});
        }
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const uint32_t a = base + uint32_t(j * (nu + 1) + i), b = a + 1, c = a + uint32_t(nu + 1),
                           d = c + 1;
            // At a pole one edge of the quad collapses; its degenerate triangle is left out.
            auto same = [&](uint32_t x, uint32_t y) {
                return glm::length(m.vertices[x].position - m.vertices[y].position) < 1e-6f;
            };
            if (!same(a, b)) m.indices.insert(m.indices.end(), {a, b, d});
            if (!same(c, d)) m.indices.insert(m.indices.end(), {a, d, c});
        }
}

// A disc of radius r at height y facing `up` (+1 or -1), textured by planar projection: u along +x,
// v along -z on the top (as the plane) and along +z underneath, so both read right way round from outside.
void addCap(ShapeMesh& m, float r, float y, float up, float repeats)
{
    constexpr int kSegments = 96;
    const auto centre = uint32_t(m.vertices.size());
    const glm::vec3 n(0.0f, up, 0.0f);
    const glm::vec4 t(1.0f, 0.0f, 0.0f, 1.0f); // cross(n, +x) is -z on top, +z underneath: v's direction
    auto uvOf = [&](float x, float z) { return glm::vec2(x, -up * z) * repeats; };
    m.vertices.push_back({{0.0f, y, 0.0f}, n, t, uvOf(0.0f, 0.0f)});
    for (int i = 0; i <= kSegments; ++i) {
        const float phi = float(i) / kSegments * 2.0f * kPi;
        const float x = r * std::sin(phi), z = r * std::cos(phi);
        m.vertices.push_back({{x, y, z}, n, t, uvOf(x, z)});
    }
    for (int i = 0; i < kSegments; ++i) {
        const uint32_t a = centre + 1 + uint32_t(i), b = a + 1;
        // Counter-clockwise seen from outside: phi runs counter-clockwise seen from above.
        if (up > 0)
            m.indices.insert(m.indices.end(), {centre, a, b});
        else
            m.indices.insert(m.indices.end(), {centre, b, a});
    }
}

// Whole repeats around a closed shape, so the texture meets itself at the seam.
float repeatsAround(float circumference, float tiling)
{
    return std::max(1.0f, std::round(circumference * kRepeatsPerUnit * tiling));
}

} // namespace

ShapeMesh makeShape(MaterialShape shape, float tiling)
{
    ShapeMesh m;
    const float perUnit = kRepeatsPerUnit * tiling;
    switch (shape) {
    case MaterialShape::Plane:
        // 2 x 2 in xz facing +y: u along +x, v along -z (upwards on screen seen from the front).
        addPatch(m, 1, 1, glm::vec2(2.0f * perUnit), [](float u, float v, glm::vec3& p, glm::vec3& n) {
            p = {u * 2.0f - 1.0f, 0.0f, 1.0f - v * 2.0f};
            n = {0.0f, 1.0f, 0.0f};
        });
        m.uvMax = glm::vec2(2.0f * perUnit);
        break;
    case MaterialShape::Cube: {
        // Side 1.2; face f spans (right, up) with right = cross(up, out), so every face reads upright.
        const glm::vec3 outs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        const glm::vec3 ups[6] = {{0, 1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}};
        for (int f = 0; f < 6; ++f) {
            const glm::vec3 out = outs[f], up = ups[f], right = glm::cross(up, out);
            addPatch(m, 1, 1, glm::vec2(1.2f * perUnit), [&](float u, float v, glm::vec3& p, glm::vec3& n) {
                p = (out + right * (u * 2.0f - 1.0f) + up * (v * 2.0f - 1.0f)) * 0.6f;
                n = out;
            });
        }
        m.uvMax = glm::vec2(1.2f * perUnit);
        break;
    }
    case MaterialShape::Sphere: {
        // Radius 0.9. u runs around from +z towards +x (rightwards seen from outside), v from the south
        // pole to the north.
        const float r = 0.9f;
        addPatch(m, 96, 48, glm::vec2(repeatsAround(2 * kPi * r, tiling), kPi * r * perUnit),
                 [r](float u, float v, glm::vec3& p, glm::vec3& n) {
                     const float phi = u * 2.0f * kPi, theta = v * kPi;
                     n = {std::sin(theta) * std::sin(phi), -std::cos(theta), std::sin(theta) * std::cos(phi)};
                     p = n * r;
                 });
        break;
    }
    case MaterialShape::Cylinder: {
        // Radius 0.6, height 1.6 centred on the origin, with caps.
        const float r = 0.6f, half = 0.8f;
        addPatch(m, 96, 1, glm::vec2(repeatsAround(2 * kPi * r, tiling), 2 * half * perUnit),
                 [=](float u, float v, glm::vec3& p, glm::vec3& n) {
                     const float phi = u * 2.0f * kPi;
                     n = {std::sin(phi), 0.0f, std::cos(phi)};
                     p = {n.x * r, v * 2 * half - half, n.z * r};
                 });
        addCap(m, r, half, 1.0f, perUnit);
        addCap(m, r, -half, -1.0f, perUnit);
        break;
    }
    }
    return m;
}

} // namespace strata
