// The mesher must produce closed, consistently wound 2-manifolds of the right topology, on the surface,
// with normals from the gradient, whatever the block size and thread count.

#include "DensityEvaluation.h"
#include "MarchingCubesMesher.h"
#include "MarchingCubesTables.h"
#include "TestFields.h"

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <bit>

namespace strata {
namespace {

constexpr float kRadius = 0.8f;

ScalarField sphere(int n)
{
    return test::sampleField(glm::ivec3(n), glm::vec3(-1), glm::vec3(1),
                             [](glm::vec3 p) { return kRadius - glm::length(p); });
}

ScalarField torus(int n, float major = 0.6f, float minor = 0.25f)
{
    return test::sampleField(glm::ivec3(n), glm::vec3(-1), glm::vec3(1), [=](glm::vec3 p) {
        const float ring = glm::length(glm::vec2(p.x, p.z)) - major;
        return minor - glm::length(glm::vec2(ring, p.y));
    });
}

TEST(MarchingCubesTables, EveryCrossedEdgeIsUsedAndComplementsAgree)
{
    const auto& t = mc::kTables;
    for (int c = 0; c < 256; ++c) {
        uint16_t crossed = 0;
        for (int e = 0; e < 12; ++e) {
            const bool a = (c >> mc::kEdgeCorners[size_t(e)][0]) & 1,
                       b = (c >> mc::kEdgeCorners[size_t(e)][1]) & 1;
            if (a != b) crossed = uint16_t(crossed | (1u << e));
        }
        EXPECT_EQ(t.edgeMask[size_t(c)], crossed) << "case " << c;
        uint16_t used = 0;
        ASSERT_LE(t.triangleCount[size_t(c)], mc::kMaxTriangles);
        for (int k = 0; k < t.triangleCount[size_t(c)] * 3; ++k)
            used = uint16_t(used | (1u << t.triangles[size_t(c)][size_t(k)]));
        EXPECT_EQ(used, crossed) << "case " << c << " must use exactly its crossed edges";
        // Every loop of n crossed edges gives n - 2 triangles, so counts are popcount - 2 * loops.
        EXPECT_EQ((std::popcount(unsigned(crossed)) - t.triangleCount[size_t(c)]) % 2, 0) << "case " << c;
    }
}

TEST(MarchingCubesMesher, SphereIsAClosedManifoldOnTheSurface)
{
    const ScalarField f = sphere(64);
    MarchingCubesMesher mesher;
    const Mesh m = mesher.mesh(f, {2, 16});
    ASSERT_GT(m.triangleCount(), 1000u);
    const test::Topology t = test::topology(m);
    EXPECT_EQ(t.boundaryEdges, 0u);
    EXPECT_EQ(t.nonManifoldEdges, 0u);
    EXPECT_EQ(t.inconsistentEdges, 0u) << "winding must be consistent";
    EXPECT_EQ(t.degenerateTriangles, 0u);
    EXPECT_EQ(t.eulerCharacteristic, 2);

    const float voxel = f.geometry.spacing.x;
    float worstDistance = 0, worstAngle = 0;
    for (size_t v = 0; v < m.vertexCount(); ++v) {
        const glm::vec3 p = m.positions[v];
        worstDistance = std::max(worstDistance, std::abs(glm::length(p) - kRadius));
        const float cosAngle = glm::dot(m.normals[v], glm::normalize(p));
        worstAngle = std::max(worstAngle, glm::degrees(std::acos(std::min(1.0f, cosAngle))));
    }
    // Linear interpolation of a distance field along an edge errs by at most the edge's sagitta,
    // h^2 / (8 R) ~ 0.005 voxel here; allow 5% of a voxel.
    EXPECT_LT(worstDistance, 0.05f * voxel);
    // Central differences of |p| are exact to O(h^2 / R^2): well under a degree at 40 voxels of radius.
    EXPECT_LT(worstAngle, 2.0f);

    // Front faces point outward: the geometric normal agrees with the vertex normals.
    for (size_t i = 0; i < m.triangleCount(); ++i) {
        const glm::vec3 a = m.positions[m.indices[i * 3]], b = m.positions[m.indices[i * 3 + 1]],
                        c = m.positions[m.indices[i * 3 + 2]];
        ASSERT_GT(glm::dot(glm::cross(b - a, c - a), a), 0.0f) << "triangle " << i << " is wound inward";
    }
}

// A field with infinite and NaN samples (density.epsilon = 0 made them at pillar centres): no vertex of
// the mesh is non-finite; the triangles that needed one are dropped and counted.
TEST(MarchingCubesMesher, NonFiniteSamplesNeverBecomeVertices)
{
    ScalarField f = sphere(32);
    const size_t centre = f.index(16, 16, 16);
    const size_t onSurface = f.index(16, 16, 16 + 11); // near the radius: an edge there crosses zero
    for (size_t i : {centre, onSurface, onSurface + 1}) f.values[i] = std::numeric_limits<float>::infinity();
    f.values[f.index(16, 16 + 11, 16)] = std::numeric_limits<float>::quiet_NaN();
    MarchingCubesMesher mesher;
    Mesh m;
    const MeshStats stats = mesher.meshInto(f, {1, 16}, m);
    ASSERT_GT(m.triangleCount(), 100u);
    for (const glm::vec3& p : m.positions)
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    for (const glm::vec3& n : m.normals) ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertexCount());
    EXPECT_GT(stats.droppedTriangles, 0u);
}

TEST(MarchingCubesMesher, MidpointInterpolationPutsVerticesHalfwayAlongEdges)
{
    // The seed's figure 11 (a, b): the same triangles as linear interpolation, every vertex at the middle
    // of its edge, so the sphere is visibly terraced (errors up to half a voxel instead of ~0).
    const ScalarField f = sphere(40);
    MarchingCubesMesher mesher;
    const Mesh linear = mesher.mesh(f, {1, 16});
    MeshOptions options{1, 16};
    options.interpolation = MeshInterpolation::Midpoint;
    const Mesh midpoint = mesher.mesh(f, options);
    ASSERT_EQ(midpoint.triangleCount(), linear.triangleCount());
    EXPECT_EQ(test::topology(midpoint).eulerCharacteristic, 2);
    const glm::vec3 lo = f.geometry.origin, h = f.geometry.spacing;
    float worst = 0;
    for (const glm::vec3& p : midpoint.positions) {
        const glm::vec3 cell = (p - lo) / h;
        // Exactly one coordinate sits at .5, the other two on grid points.
        int halves = 0;
        for (int a = 0; a < 3; ++a) {
            const float frac = cell[a] - std::floor(cell[a]);
            if (std::abs(frac - 0.5f) < 1e-3f)
                ++halves;
            else
                ASSERT_TRUE(frac < 1e-3f || frac > 1 - 1e-3f) << "off-grid coordinate " << cell[a];
        }
        ASSERT_EQ(halves, 1);
        worst = std::max(worst, std::abs(glm::length(p) - kRadius));
    }
    EXPECT_GT(worst, 0.3f * h.x) << "midpoints must differ visibly from the linear surface";
    EXPECT_LT(worst, 0.51f * h.x * std::sqrt(3.0f));
}

TEST(MarchingCubesMesher, TorusHasEulerCharacteristicZero)
{
    MarchingCubesMesher mesher;
    const Mesh m = mesher.mesh(torus(72), {2, 20});
    const test::Topology t = test::topology(m);
    EXPECT_EQ(t.boundaryEdges, 0u);
    EXPECT_EQ(t.nonManifoldEdges, 0u);
    EXPECT_EQ(t.eulerCharacteristic, 0);
}

TEST(MarchingCubesMesher, TrianglesDoNotDependOnBlockSizeOrThreads)
{
    // A torus off-centre so block seams cut it in many places.
    const ScalarField f =
        test::sampleField(glm::ivec3(61, 47, 53), glm::vec3(-1), glm::vec3(1), [](glm::vec3 p) {
            const glm::vec3 q = p - glm::vec3(0.07f, -0.05f, 0.03f);
            const float ring = glm::length(glm::vec2(q.x, q.z)) - 0.55f;
            return 0.3f - glm::length(glm::vec2(ring, q.y)) +
                   0.05f * std::sin(9.0f * p.x) * std::cos(7.0f * p.z);
        });
    MarchingCubesMesher mesher;
    const Mesh reference = mesher.mesh(f, {1, 1000}); // one block, one thread
    const auto expected = test::canonicalTriangles(reference);
    ASSERT_FALSE(expected.empty());
    for (int blockCells : {5, 7, 16, 48}) {
        for (int threads : {1, 2, 3}) {
            const Mesh m = mesher.mesh(f, {threads, blockCells});
            EXPECT_EQ(m.vertexCount(), reference.vertexCount())
                << "block " << blockCells << ", threads " << threads;
            EXPECT_EQ(test::canonicalTriangles(m), expected)
                << "block " << blockCells << ", threads " << threads;
            const test::Topology t = test::topology(m);
            EXPECT_EQ(t.boundaryEdges, 0u) << "unwelded seam, block " << blockCells;
        }
    }
}

TEST(MarchingCubesMesher, SurfaceOpenAtTheGridBoundaryIsOpenThere)
{
    // A plane y = 0.1 crossing the whole volume: a grid-sized sheet with a boundary but no inner holes.
    const ScalarField f = test::sampleField(glm::ivec3(20), glm::vec3(-1), glm::vec3(1),
                                            [](glm::vec3 p) { return 0.1f - p.y; });
    MarchingCubesMesher mesher;
    const Mesh m = mesher.mesh(f, {2, 6});
    EXPECT_EQ(m.triangleCount(), size_t(19 * 19 * 2));
    EXPECT_EQ(test::topology(m).eulerCharacteristic, 1) << "a disc";
    for (const glm::vec3& n : m.normals) EXPECT_NEAR(n.y, 1.0f, 1e-5f);
}

TEST(MarchingCubesMesher, EmptyAndFullFieldsGiveNoTriangles)
{
    MarchingCubesMesher mesher;
    EXPECT_TRUE(mesher
                    .mesh(test::sampleField(glm::ivec3(9), glm::vec3(-1), glm::vec3(1),
                                            [](glm::vec3) { return -1.0f; }))
                    .empty());
    EXPECT_TRUE(mesher
                    .mesh(test::sampleField(glm::ivec3(9), glm::vec3(-1), glm::vec3(1),
                                            [](glm::vec3) { return 1.0f; }))
                    .empty());
    ScalarField tooSmall;
    tooSmall.resize(GridGeometry::spanning(glm::ivec3(1, 5, 5), glm::vec3(0), glm::vec3(1)));
    EXPECT_TRUE(mesher.mesh(tooSmall).empty());
}

TEST(MarchingCubesMesher, ReusedMesherGivesTheSameMeshTwice)
{
    MarchingCubesMesher mesher;
    Mesh m;
    mesher.meshInto(sphere(40), {2, 8}, m);
    const auto first = test::canonicalTriangles(m);
    mesher.meshInto(torus(40), {2, 8}, m);
    mesher.meshInto(sphere(40), {2, 8}, m);
    EXPECT_EQ(test::canonicalTriangles(m), first);
}

// Samples of exactly 0 beside the surface: every crossed edge that meets such a point puts its vertex on
// it (t = 0 or 1), so triangles between two of them have no area. The mesher merges those vertices and
// drops those triangles, and the sphere stays closed.
TEST(MarchingCubesMesher, VerticesOnOneGridPointMakeNoZeroAreaTriangles)
{
    ScalarField f = sphere(32);
    const glm::ivec3 n = f.geometry.points;
    size_t zeroed = 0;
    for (int k = 1; k < n.z - 1; k += 3)
        for (int j = 1; j < n.y - 1; j += 3)
            for (int i = 1; i < n.x - 1; i += 3) {
                if (f.at(i, j, k) >= 0.0f) continue;
                int solid = 0;
                for (const glm::ivec3 d : {glm::ivec3(1, 0, 0), glm::ivec3(0, 1, 0), glm::ivec3(0, 0, 1)})
                    solid +=
                        (f.at(i + d.x, j + d.y, k + d.z) > 0.0f) + (f.at(i - d.x, j - d.y, k - d.z) > 0.0f);
                if (solid < 2) continue;
                f.values[f.index(i, j, k)] = 0.0f;
                ++zeroed;
            }
    ASSERT_GT(zeroed, 10u);
    MarchingCubesMesher mesher;
    Mesh m;
    const MeshStats stats = mesher.meshInto(f, {2, 8}, m);
    EXPECT_GT(stats.zeroAreaTriangles, 0u);
    const test::Topology t = test::topology(m);
    EXPECT_EQ(t.zeroAreaTriangles, 0u);
    EXPECT_EQ(t.degenerateTriangles, 0u);
    EXPECT_EQ(t.boundaryEdges, 0u);
    EXPECT_EQ(t.nonManifoldEdges, 0u);
    EXPECT_EQ(t.inconsistentEdges, 0u);
    EXPECT_EQ(t.eulerCharacteristic, 2);
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertexCount());
    // The same mesh whatever the blocks and threads.
    EXPECT_EQ(test::canonicalTriangles(mesher.mesh(f, {1, 1000})), test::canonicalTriangles(m));
}

// A ball the grid cuts on all six faces, capped (mesh.capBounds, capGridBounds): closed, one sphere's
// topology, with flat caps on the bounds whose normals point straight out of the solid.
TEST(MarchingCubesMesher, CappedBoundsCloseASurfaceTheGridCuts)
{
    ScalarField f = test::sampleField(glm::ivec3(33), glm::vec3(-1), glm::vec3(1),
                                      [](glm::vec3 p) { return 1.3f - glm::length(p); });
    MarchingCubesMesher mesher;
    EXPECT_GT(test::topology(mesher.mesh(f, {2, 8})).boundaryEdges, 0u) << "uncapped, the grid cuts it open";
    capGridBounds(f);
    const Mesh m = mesher.mesh(f, {2, 8});
    const test::Topology t = test::topology(m);
    EXPECT_EQ(t.boundaryEdges, 0u);
    EXPECT_EQ(t.nonManifoldEdges, 0u);
    EXPECT_EQ(t.inconsistentEdges, 0u);
    EXPECT_EQ(t.zeroAreaTriangles, 0u);
    EXPECT_EQ(t.eulerCharacteristic, 2);
    int caps[6] = {};
    float worstCentre = 1;
    for (size_t i = 0; i < m.vertexCount(); ++i) {
        const glm::vec3 p = m.positions[i], nrm = m.normals[i];
        for (int a = 0; a < 3; ++a) {
            ASSERT_LE(std::abs(p[a]), 1.0f) << "inside the grid";
            if (std::abs(p[a]) < 1.0f) continue;
            const float out = p[a] > 0 ? 1.0f : -1.0f;
            ++caps[a * 2 + (p[a] > 0)];
            ASSERT_GT(nrm[a] * out, 0.0f) << "a cap's normal points out of the solid";
            // Away from the rim (the ball reaches 0.83 into each face) the cap is flat: normal = the axis.
            glm::vec2 along(p[(a + 1) % 3], p[(a + 2) % 3]);
            if (glm::length(along) < 0.6f) worstCentre = std::min(worstCentre, nrm[a] * out);
        }
    }
    for (int face = 0; face < 6; ++face) EXPECT_GT(caps[face], 100) << "face " << face;
    EXPECT_GT(worstCentre, 0.9999f);
}

} // namespace
} // namespace strata
