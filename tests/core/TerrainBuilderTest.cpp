#include "TerrainBuilder.h"
#include "ProjectFile.h"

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
