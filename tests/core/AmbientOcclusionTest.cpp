#include "AmbientOcclusion.h"
#include "DensityEvaluation.h"
#include "MarchingCubesMesher.h"
#include "Project.h"

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace strata {
namespace {

TEST(AmbientOcclusion, DirectionsAreUnitAndWellSpread)
{
    const auto dirs = aoDirections(32);
    ASSERT_EQ(dirs.size(), 32u);
    glm::vec3 sum(0.0f);
    float closest = 1e9f;
    for (size_t i = 0; i < dirs.size(); ++i) {
        EXPECT_NEAR(glm::length(dirs[i]), 1.0f, 1e-5f);
        sum += dirs[i];
        for (size_t j = i + 1; j < dirs.size(); ++j)
            closest = std::min(closest, glm::distance(dirs[i], dirs[j]));
    }
    EXPECT_LT(glm::length(sum), 0.1f) << "balanced over the sphere";
    // 32 points on a unit sphere: the best packing's nearest pair is ~0.64 apart; accept 0.5.
    EXPECT_GT(closest, 0.5f);
}

// A sphere is open everywhere; a sphere inside a larger shell (a cave) is occluded everywhere.
TEST(AmbientOcclusion, OpenSurfacesAreLitAndEnclosedOnesDark)
{
    DensitySettings d = Project::defaults().density;
    d.octaves.clear();
    d.preset = DensityPreset::Sphere;
    d.radius = 0.5f;
    const DensityKernel sphere(d);
    ScalarField field;
    evaluateDensity(sphere, GridGeometry::spanning(glm::ivec3(48), glm::vec3(-1), glm::vec3(1)), field);
    MarchingCubesMesher mesher;
    Mesh m = mesher.mesh(field);
    AoSettings ao{32, 6.0f, 1.0f, 1.0f};
    computeAmbientOcclusion(field, sphere, ao, m);
    ASSERT_EQ(m.ao.size(), m.vertexCount());
    for (float a : m.ao) EXPECT_EQ(a, 1.0f) << "a convex body does not occlude itself";

    // A slab y < 0 with a pit: vertices at the bottom of the pit see less sky than the flat ground.
    d.preset = DensityPreset::Terrain;
    d.groundHeight = 0.0f;
    ScalarField pit = field;
    for (int k = 0; k < 48; ++k)
        for (int j = 0; j < 48; ++j)
            for (int i = 0; i < 48; ++i) {
                const glm::vec3 p = pit.geometry.position(i, j, k);
                const float ground = -p.y;
                const float hole = 0.15f - glm::length(glm::vec2(p.x, p.z)); // a shaft of radius 0.15
                pit.values[pit.index(i, j, k)] = std::min(ground, -hole);
            }
    const DensityKernel flat(d);
    Mesh pm = mesher.mesh(pit);
    computeAmbientOcclusion(pit, flat, ao, pm);
    float flatAo = 0, pitAo = 1;
    for (size_t v = 0; v < pm.vertexCount(); ++v) {
        const glm::vec3 p = pm.positions[v];
        const float r = glm::length(glm::vec2(p.x, p.z));
        if (r > 0.6f && r < 0.7f && std::abs(p.y) < 0.02f) flatAo = std::max(flatAo, pm.ao[v]);
        if (r < 0.2f && p.y < -0.5f && p.y > -0.7f) pitAo = std::min(pitAo, pm.ao[v]);
    }
    EXPECT_GT(flatAo, 0.9f);
    EXPECT_LT(pitAo, 0.5f) << "deep in the shaft most rays hit the walls";

    // Strength 0.5 halves the darkening.
    Mesh half = pm;
    ao.strength = 0.5f;
    computeAmbientOcclusion(pit, flat, ao, half);
    for (size_t v = 0; v < pm.vertexCount(); v += 97)
        EXPECT_NEAR(1.0f - half.ao[v], 0.5f * (1.0f - pm.ao[v]), 1e-5f);
}

} // namespace
} // namespace strata
