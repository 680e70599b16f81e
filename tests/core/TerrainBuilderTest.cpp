#include "TerrainBuilder.h"
#include "ProjectFile.h"
#include "OrbitCamera.h"

#include <glm/common.hpp>
#include <glm/mat4x4.hpp>
#include <cmath>

#include <gtest/gtest.h>

#include <chrono>

namespace strata {
namespace {

Project bundled(const char* name)
{
    const ProjectLoad r = loadProject(
        QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/%1.strata.json").arg(QLatin1String(name)));
    EXPECT_TRUE(r.ok());
    return *r.project;
}

TEST(TerrainBuilder, BuildsTheSphereInTwoStages)
{
    TerrainBuilder b;
    Mesh m;
    TerrainBuildStats stats;
    ASSERT_TRUE(b.buildMesh(bundled("sphere"), m, stats, 2));
    EXPECT_GT(m.triangleCount(), 10000u);
    EXPECT_TRUE(m.ao.empty()) << "occlusion is the second stage";
    EXPECT_EQ(stats.voxels, size_t(96 * 96 * 96));
    EXPECT_EQ(stats.blocks, 8u);
    ASSERT_TRUE(b.buildOcclusion(bundled("sphere"), m, stats, 2));
    EXPECT_EQ(m.ao.size(), m.vertexCount());
}

TEST(TerrainBuilder, CancelledBuildsStopEarlyAndSaySo)
{
    TerrainBuilder b;
    Mesh m;
    TerrainBuildStats stats;
    CancelFlag cancel{true};
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_FALSE(b.buildMesh(bundled("cascades"), m, stats, 2, &cancel));
    EXPECT_FALSE(b.buildOcclusion(bundled("cascades"), m, stats, 2, &cancel));
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    // A full build takes ~1 s on two cores; a cancelled one does no slice, block or chunk of work.
    EXPECT_LT(ms, 200.0);
    EXPECT_TRUE(m.empty());
}

} // namespace
} // namespace strata

namespace strata {
namespace {

// The bundled projects open with their whole terrain in view in a 16:9 window (the default camera used
// to cut the cascades pillars' tops): every vertex of the mesh projects inside the frame.
TEST(TerrainBuilder, TheBundledProjectsOpenWithTheWholeTerrainInViewAt16By9)
{
    for (const char* name : {"cascades", "sphere", "terrain", "torus"}) {
        const ProjectLoad r = loadProject(
            QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/%1.strata.json").arg(QLatin1String(name)),
            {QStringLiteral("grid.voxelsPerBlock=12"), QStringLiteral("ao.rays=1")});
        ASSERT_TRUE(r.ok()) << name;
        Mesh m;
        TerrainBuilder().build(*r.project, m, 2);
        ASSERT_FALSE(m.empty()) << name;
        const CameraSettings& c = r.project->camera;
        const glm::mat4 clip = OrbitCamera::projection(c, 16.0f / 9.0f, 0.01f, 1000.0f) * OrbitCamera::view(c);
        float widest = 0, tallest = 0;
        for (const glm::vec3& p : m.positions) {
            const glm::vec4 q = clip * glm::vec4(p, 1.0f);
            ASSERT_GT(q.w, 0.0f) << name;
            widest = std::max(widest, std::abs(q.x / q.w));
            tallest = std::max(tallest, std::abs(q.y / q.w));
        }
        // In view with a margin, and not lost in it either.
        EXPECT_LE(widest, 0.95f) << name << ": the terrain runs off the left or right of the frame";
        EXPECT_LE(tallest, 0.95f) << name << ": the terrain runs off the top or bottom of the frame";
        EXPECT_GT(std::max(widest, tallest), 0.6f) << name << ": the terrain is small in the frame";
    }
}

} // namespace
} // namespace strata
