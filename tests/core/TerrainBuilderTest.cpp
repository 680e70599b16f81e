#include "TerrainBuilder.h"
#include "OrbitCamera.h"
#include "ProjectFile.h"
#include "TestFields.h"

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

// mesh.capBounds closes the default project where its rock meets the grid's bounds (the pillars' tops
// were hollow tubes, the sides open where the rock is cut): every edge in exactly two triangles, wound
// consistently, the caps facing out of the solid. Off (the default), the bundled look keeps its openings.
TEST(TerrainBuilder, CappingClosesTheDefaultProjectWhereItMeetsTheBounds)
{
    const auto load = [](const QStringList& sets) {
        const ProjectLoad r = loadProject(
            QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/cascades.strata.json"),
            QStringList{QStringLiteral("grid.voxelsPerBlock=16"), QStringLiteral("ao.strength=0")} + sets);
        EXPECT_TRUE(r.ok());
        return *r.project;
    };
    Mesh open, closed;
    TerrainBuilder().build(load({}), open, 2);
    const Project capped = load({QStringLiteral("mesh.capBounds=true")});
    TerrainBuilder().build(capped, closed, 2);
    const test::Topology o = test::topology(open), c = test::topology(closed);
    EXPECT_GT(o.boundaryEdges, 100u) << "off by default: the bundled look is unchanged";
    ASSERT_GT(closed.triangleCount(), open.triangleCount());
    EXPECT_EQ(c.boundaryEdges, 0u);
    EXPECT_EQ(c.nonManifoldEdges, 0u);
    EXPECT_EQ(c.inconsistentEdges, 0u) << "the caps are wound as the rest of the mesh";
    EXPECT_EQ(c.degenerateTriangles, 0u);
    EXPECT_EQ(c.zeroAreaTriangles, 0u);

    // The caps lie on the bounds and face out of the solid: a triangle with its three vertices on one face
    // of the box has its geometric normal and its vertices' normals pointing out through that face.
    const glm::vec3 lo = capped.grid.boundsMin, hi = capped.grid.boundsMax;
    int capsPerFace[6] = {};
    for (size_t t = 0; t < closed.triangleCount(); ++t) {
        const uint32_t* v = &closed.indices[t * 3];
        const glm::vec3 a = closed.positions[v[0]], b = closed.positions[v[1]], d = closed.positions[v[2]];
        for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side) {
                const float bound = side ? hi[axis] : lo[axis];
                if (a[axis] != bound || b[axis] != bound || d[axis] != bound) continue;
                ++capsPerFace[axis * 2 + side];
                const float out = side ? 1.0f : -1.0f;
                ASSERT_GT(glm::cross(b - a, d - a)[axis] * out, 0.0f) << "cap triangle " << t << " faces in";
                for (int k = 0; k < 3; ++k)
                    ASSERT_GT(closed.normals[v[k]][axis] * out, 0.0f) << "cap vertex " << v[k];
            }
    }
    // The pillars' tops (about 200 cap triangles at this resolution), and the rock cut on every other side.
    EXPECT_GT(capsPerFace[3], 100) << "the pillars' tops";
    for (int face = 0; face < 6; ++face) EXPECT_GT(capsPerFace[face], 0) << "face " << face;
}

} // namespace
} // namespace strata
