// The sculpt layer (issue 15): sparse offsets, brushes, and the layer in the project file.

#include "SculptBrush.h"
#include "HalfFloat.h"
#include "SculptLayer.h"
#include "SculptLayerJson.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <QJsonDocument>
#include <QtEndian>

#include <cmath>
#include <limits>

using namespace strata;

namespace {

// A lattice of 0.05 units from the origin, and a ball of rock of radius 1 at the origin.
const SculptLattice kLattice{glm::vec3(-2.0f), 0.05f};
float ball(glm::vec3 p)
{
    return 1.0f - glm::length(p);
}

GridGeometry latticeGrid(glm::ivec3 points, glm::ivec3 firstSample = glm::ivec3(0))
{
    GridGeometry g;
    g.points = points;
    g.origin = kLattice.origin + kLattice.spacing * glm::vec3(firstSample);
    g.spacing = glm::vec3(kLattice.spacing);
    return g;
}

} // namespace

TEST(SculptLayer, SamplesAcrossBlocksAndNegativeIndices)
{
    SculptLayer layer(kLattice);
    layer.set({-1, -1, -1}, 2.0f);
    layer.set({7, 8, 0}, -3.0f);
    layer.set({-9, 0, 16}, 0.5f);
    EXPECT_EQ(layer.at({-1, -1, -1}), 2.0f);
    EXPECT_EQ(layer.at({7, 8, 0}), -3.0f);
    EXPECT_EQ(layer.at({-9, 0, 16}), 0.5f);
    EXPECT_EQ(layer.at({0, 0, 0}), 0.0f);
    EXPECT_EQ(layer.blocks().size(), 3u);
    // Halfway between two samples, trilinear reads the mean.
    EXPECT_NEAR(layer.sample(kLattice.origin + kLattice.spacing * glm::vec3(7.0f, 8.5f, 0.0f)), -1.5f, 1e-5f);
}

TEST(SculptLayer, CopiesShareBlocksUntilWritten)
{
    SculptLayer before(kLattice);
    before.set({1, 1, 1}, 1.0f);
    before.set({20, 1, 1}, 1.0f);
    SculptLayer after = before;
    after.set({1, 1, 1}, 5.0f);
    EXPECT_EQ(before.at({1, 1, 1}), 1.0f) << "an undo step's layer must not change";
    EXPECT_EQ(after.at({1, 1, 1}), 5.0f);
    EXPECT_EQ(before.blocks().at(SculptLayer::blockOf({20, 1, 1})), after.blocks().at(SculptLayer::blockOf({20, 1, 1})))
        << "an untouched block is shared, not copied";
    EXPECT_NE(before.blocks().at(SculptLayer::blockOf({1, 1, 1})), after.blocks().at(SculptLayer::blockOf({1, 1, 1})));
}

TEST(SculptLayer, OffsetsAreHeldAsTheHalvesTheFileStores)
{
    SculptLayer layer(kLattice);
    layer.set({0, 0, 0}, 0.1f);
    EXPECT_NE(layer.at({0, 0, 0}), 0.1f);
    EXPECT_NEAR(layer.at({0, 0, 0}), 0.1f, 1e-4f);
    EXPECT_EQ(layer.at({0, 0, 0}), 0.0999755859375f) << "the half nearest 0.1";
    layer.set({1, 0, 0}, 1e9f);
    EXPECT_EQ(layer.at({1, 0, 0}), roundToHalf(kSculptMaxOffset)) << "a runaway offset stays finite";
}

TEST(SculptLayer, ZeroBlocksEqualNoBlocks)
{
    SculptLayer a(kLattice);
    SculptLayer b(kLattice);
    b.set({3, 3, 3}, 1.0f);
    EXPECT_FALSE(a == b);
    b.set({3, 3, 3}, 0.0f);
    EXPECT_TRUE(a == b);
    b.prune();
    EXPECT_TRUE(b.empty());
    EXPECT_FALSE(a == SculptLayer(SculptLattice{glm::vec3(0.0f), 0.05f})) << "another lattice";
}

TEST(SculptLayer, AddsExactlyOnItsLatticeAndTrilinearlyElsewhere)
{
    SculptLayer layer(kLattice);
    for (int i = 0; i < 12; ++i) layer.set({10 + i, 11, 12 - i}, float(i) - 5.5f);

    ScalarField exact;
    exact.resize(latticeGrid({30, 30, 30}, {2, 3, 1}));
    std::fill(exact.values.begin(), exact.values.end(), 1.0f);
    layer.addTo(exact, 2);
    for (int k = 0; k < 30; ++k)
        for (int j = 0; j < 30; ++j)
            for (int i = 0; i < 30; ++i)
                ASSERT_EQ(exact.at(i, j, k), 1.0f + layer.at(glm::ivec3(i + 2, j + 3, k + 1))) << i << " " << j << " " << k;

    // What the GPU adds (offsetsOn) is what addTo added.
    const SculptGridOffsets offsets = layer.offsetsOn(exact.geometry);
    ASSERT_FALSE(offsets.empty());
    for (int k = 0; k < offsets.size.z; ++k)
        for (int j = 0; j < offsets.size.y; ++j)
            for (int i = 0; i < offsets.size.x; ++i) {
                const glm::ivec3 f = offsets.first + glm::ivec3(i, j, k);
                ASSERT_EQ(offsets.values[size_t((k * offsets.size.y + j) * offsets.size.x + i)],
                          exact.at(f.x, f.y, f.z) - 1.0f);
            }

    ScalarField other;
    other.resize(GridGeometry::spanning({23, 19, 21}, glm::vec3(-1.6f), glm::vec3(-1.1f)));
    layer.addTo(other, 2);
    for (int k = 0; k < 21; ++k)
        for (int j = 0; j < 19; ++j)
            for (int i = 0; i < 23; ++i)
                ASSERT_NEAR(other.at(i, j, k), layer.sample(other.geometry.position(i, j, k)), 1e-6f);
}

TEST(SculptBrush, WeightEasesFromCoreToRim)
{
    EXPECT_EQ(brushWeight(0.0f, 0.5f), 1.0f);
    EXPECT_EQ(brushWeight(0.5f, 0.5f), 1.0f);
    EXPECT_NEAR(brushWeight(0.75f, 0.5f), 0.5f, 1e-6f);
    EXPECT_EQ(brushWeight(1.0f, 0.5f), 0.0f);
    EXPECT_EQ(brushWeight(0.99f, 0.0f), 1.0f) << "no falloff: a hard edge";
    EXPECT_GT(brushWeight(0.1f, 1.0f), brushWeight(0.5f, 1.0f));
}

TEST(SculptBrush, AddAndCarveActOnlyWithinTheRadius)
{
    const glm::vec3 surface(0.0f, 1.0f, 0.0f);
    for (SculptTool tool : {SculptTool::Add, SculptTool::Carve}) {
        SculptLayer layer(kLattice);
        const SculptBrush brush{tool, 0.3f, 1.0f, 0.5f};
        const SculptBox changed = applyDab(layer, brush, {surface}, ball);
        ASSERT_FALSE(changed.empty());
        const float sign = tool == SculptTool::Add ? 1.0f : -1.0f;
        for (const auto& [key, block] : layer.blocks())
            for (int n = 0; n < SculptLayer::kBlockSamples; ++n) {
                const glm::ivec3 s = glm::ivec3(key[0], key[1], key[2]) * SculptLayer::kBlockSide +
                                     glm::ivec3(n % 8, (n / 8) % 8, n / 64);
                const float v = (*block)[size_t(n)];
                const float d = glm::length(kLattice.origin + kLattice.spacing * glm::vec3(s) - surface);
                if (d >= brush.radius) ASSERT_EQ(v, 0.0f) << "beyond the radius";
                else ASSERT_GE(sign * v, 0.0f);
            }
        // At the centre the surface moves by ~0.1 radius (the ball's gradient is 1).
        EXPECT_NEAR(layer.sample(surface), sign * 0.1f * brush.radius, 1e-3f);
        EXPECT_LE(changed.lo.y, surface.y - brush.radius + 1e-3f);
        EXPECT_GE(changed.hi.y, surface.y + brush.radius - 1e-3f);
    }
}

TEST(SculptBrush, SmoothEvensOutAndFlattenPullsToThePlane)
{
    // A bumpy ball (bumps six samples apart): smoothing flattens the bumps under the brush.
    auto bumpy = [](glm::vec3 p) { return ball(p) + 0.05f * std::sin(20.0f * p.x) * std::sin(20.0f * p.z); };
    SculptLayer smooth(kLattice);
    const glm::vec3 at(0.0f, 1.0f, 0.0f);
    auto roughness = [&](const SculptLayer& layer) {
        double sum = 0;
        for (int i = -4; i <= 4; ++i)
            for (int k = -4; k <= 4; ++k) {
                const glm::vec3 p = at + glm::vec3(i, 0, k) * 0.02f;
                const float d = bumpy(p) + layer.sample(p) - ball(p);
                sum += double(d) * d;
            }
        return sum;
    };
    const double before = roughness(smooth);
    for (int n = 0; n < 6; ++n) applyDab(smooth, {SculptTool::Smooth, 0.3f, 1.0f, 0.5f}, {at}, bumpy);
    EXPECT_LT(roughness(smooth), 0.5 * before);

    // Flatten at the ball's top against a horizontal plane at y = 0.95: the top comes down towards it.
    SculptLayer flat(kLattice);
    const SculptDab dab{at, glm::vec3(0.0f, 0.95f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f)};
    for (int n = 0; n < 8; ++n) applyDab(flat, {SculptTool::Flatten, 0.3f, 1.0f, 0.2f}, dab, ball);
    const float top = ball(glm::vec3(0.0f, 0.97f, 0.0f)) + flat.sample(glm::vec3(0.0f, 0.97f, 0.0f));
    EXPECT_LT(top, 0.0f) << "above the plane is air now";
    const float below = ball(glm::vec3(0.0f, 0.93f, 0.0f)) + flat.sample(glm::vec3(0.0f, 0.93f, 0.0f));
    EXPECT_GT(below, 0.0f) << "below the plane stays rock";
}

TEST(SculptBrush, RefusesDabsOutOfRange)
{
    SculptLayer layer(kLattice);
    EXPECT_TRUE(applyDab(layer, {SculptTool::Add, 0.0f, 1.0f, 0.5f}, {glm::vec3(0.0f)}, ball).empty());
    EXPECT_TRUE(applyDab(layer, {SculptTool::Add, 5.0f, 1.0f, 0.5f}, {glm::vec3(0.0f)}, ball).empty());
    EXPECT_TRUE(applyDab(layer, {SculptTool::Add, 0.3f, 0.0f, 0.5f}, {glm::vec3(0.0f)}, ball).empty());
    EXPECT_TRUE(applyDab(layer, {SculptTool::Add, 0.3f, 1.0f, 0.5f}, {glm::vec3(NAN, 0.0f, 0.0f)}, ball).empty());
    EXPECT_TRUE(layer.empty());
}

TEST(SculptBrush, DabsAreSpacedByRadiusWhateverTheMouseSpeed)
{
    const float radius = 0.4f; // a dab every 0.1
    float travelled = -1.0f;
    const std::vector<glm::vec3> first{glm::vec3(0.0f), glm::vec3(0.25f, 0.0f, 0.0f)};
    auto dabs = dabsAlong(first, radius, travelled);
    ASSERT_EQ(dabs.size(), 3u); // 0, 0.1, 0.2
    EXPECT_NEAR(dabs[2].x, 0.2f, 1e-6f);
    // The next segment goes on from 0.25: its first dab at 0.3, then 0.4 (in many small moves or one).
    std::vector<glm::vec3> small;
    for (int i = 0; i <= 20; ++i) small.push_back(glm::vec3(0.25f + 0.01f * float(i), 0.0f, 0.0f));
    dabs = dabsAlong(small, radius, travelled);
    ASSERT_EQ(dabs.size(), 2u);
    EXPECT_NEAR(dabs[0].x, 0.3f, 1e-5f);
    EXPECT_NEAR(dabs[1].x, 0.4f, 1e-5f);
}

TEST(SculptLayerJson, RoundTripsBitForBit)
{
    SculptLayer layer(kLattice);
    applyDab(layer, {SculptTool::Carve, 0.3f, 0.8f, 0.5f}, {glm::vec3(0.0f, 1.0f, 0.0f)}, ball);
    applyDab(layer, {SculptTool::Add, 0.2f, 0.5f, 0.5f}, {glm::vec3(1.0f, 0.0f, 0.0f)}, ball);
    ASSERT_GT(layer.blocks().size(), 10u);
    // Through text, as a saved file is.
    const QByteArray text = QJsonDocument(sculptLayerToJson(layer)).toJson();
    std::vector<Diagnostic> errors;
    const auto read = sculptLayerFromJson(QJsonDocument::fromJson(text).object(), QStringLiteral("sculpt"), errors);
    ASSERT_TRUE(read) << (errors.empty() ? "" : errors[0].toString().toStdString());
    EXPECT_TRUE(*read == layer);
    EXPECT_EQ(read->lattice().origin, layer.lattice().origin);
    EXPECT_EQ(read->lattice().spacing, layer.lattice().spacing);
    ASSERT_EQ(read->blocks().size(), layer.blocks().size());
    for (const auto& [key, block] : layer.blocks())
        EXPECT_EQ(0, std::memcmp(block->data(), read->blocks().at(key)->data(), sizeof(SculptLayer::Block)));
}

TEST(SculptLayerJson, DamagedLayersAreRefusedByPath)
{
    SculptLayer layer(kLattice);
    layer.set({1, 2, 3}, 0.25f);
    const QJsonObject good = sculptLayerToJson(layer);
    auto errorFor = [](const QJsonValue& v) {
        std::vector<Diagnostic> errors;
        const auto read = sculptLayerFromJson(v, QStringLiteral("sculpt"), errors);
        EXPECT_FALSE(read);
        return errors.empty() ? QString() : errors[0].toString();
    };
    EXPECT_TRUE(errorFor(QJsonValue(3)).startsWith(QStringLiteral("sculpt: expected an object")));

    QJsonObject o = good;
    o[QStringLiteral("format")] = 2;
    EXPECT_TRUE(errorFor(o).startsWith(QStringLiteral("sculpt.format: expected 1")));

    o = good;
    o[QStringLiteral("spacing")] = -1;
    EXPECT_TRUE(errorFor(o).startsWith(QStringLiteral("sculpt.spacing:")));

    o = good;
    o[QStringLiteral("blocks")] = 2; // the data holds one
    EXPECT_EQ(errorFor(o), QStringLiteral("sculpt.data: damaged: not the base64 zlib data of 2 blocks"));

    o = good;
    QString data = o[QStringLiteral("data")].toString();
    data.chop(8);
    o[QStringLiteral("data")] = data + QStringLiteral("AAAAAAAA"); // zlib's tail broken
    EXPECT_TRUE(errorFor(o).startsWith(QStringLiteral("sculpt.data: damaged")));

    o = good;
    o[QStringLiteral("data")] = QStringLiteral("not base64 at all!");
    EXPECT_TRUE(errorFor(o).startsWith(QStringLiteral("sculpt.data: damaged")));

    // A non-finite offset (a layer never holds one: set() bounds them), written as valid zlib: one block
    // at (0, 0, 0) whose first half is infinity (0x7c00: low byte 0, high byte 0x7c).
    QByteArray raw(12 + 1024, '\0');
    raw[12 + 512] = char(0x7c);
    o = good;
    o[QStringLiteral("data")] = QString::fromLatin1(qCompress(raw).toBase64());
    EXPECT_TRUE(errorFor(o).contains(QStringLiteral("not a finite number"))) << errorFor(o).toStdString();
}

// ---- The layer in the project: saved, read, meshed over the procedure ----

#include "DensityEvaluation.h"
#include "DensityKernel.h"
#include "ProjectFile.h"
#include "TerrainBuilder.h"

namespace {

// The bundled rock with a tunnel carved through its first pillar at mid-height.
struct CarvedRock {
    Project project = Project::defaults();
    glm::vec3 tunnel{0.0f};

    CarvedRock()
    {
        const Pillar& pillar = project.density.pillars.at(0);
        tunnel = glm::vec3(pillar.x, 0.0f, pillar.z);
        SculptLayer layer(SculptLattice::ofGrid(GridGeometry::fromSettings(project.grid)));
        const DensityKernel density(project.density);
        const DensityAt procedural = [&](glm::vec3 p) { return density(p); };
        for (int n = 0; n < 40; ++n)
            applyDab(layer, {SculptTool::Carve, 0.35f, 1.0f, 0.3f}, {tunnel}, procedural);
        project.sculpt = SculptEdits::of(std::move(layer));
    }
};

} // namespace

TEST(SculptProject, SavedAndReadBackTheFieldIsIdentical)
{
    const CarvedRock rock;
    ASSERT_FALSE(rock.project.sculpt.empty());
    const ProjectLoad load = parseProject(projectToBytes(rock.project, QString()), QString());
    ASSERT_TRUE(load.ok()) << load.errors[0].toString().toStdString();
    EXPECT_TRUE(load.project->sculpt == rock.project.sculpt);
    EXPECT_EQ(load.project->sculpt.hash, rock.project.sculpt.hash);

    TerrainBuilder a, b;
    Mesh meshA, meshB;
    TerrainBuildStats stats;
    ASSERT_TRUE(a.buildMesh(rock.project, meshA, stats, 2));
    ASSERT_TRUE(b.buildMesh(*load.project, meshB, stats, 2));
    ASSERT_EQ(a.field().values.size(), b.field().values.size());
    EXPECT_EQ(0, std::memcmp(a.field().values.data(), b.field().values.data(), a.field().values.size() * 4));
    EXPECT_EQ(meshA.indices.size(), meshB.indices.size());
}

TEST(SculptProject, TheCarveStaysWhereItWasWhenThePillarMoves)
{
    CarvedRock rock;
    const DensityKernel before(rock.project.density);
    ASSERT_GT(before(rock.tunnel), 0.0f) << "the tunnel's centre is rock before sculpting";
    auto total = [](const Project& p, glm::vec3 at) {
        return DensityKernel(p.density)(at) + p.sculpt.layer->sample(at);
    };
    ASSERT_LT(total(rock.project, rock.tunnel), 0.0f) << "and air after";

    // Move the pillar a little: still through the tunnel's place. The carve is an offset at fixed world
    // positions, so the tunnel stays where it was.
    Project moved = rock.project;
    moved.density.pillars[0].x += 0.1f;
    ASSERT_GT(DensityKernel(moved.density)(rock.tunnel), 0.0f);
    EXPECT_LT(total(moved, rock.tunnel), 0.0f);
    EXPECT_TRUE(moved.sculpt == rock.project.sculpt);

    TerrainBuilder builder;
    Mesh mesh;
    TerrainBuildStats stats;
    ASSERT_TRUE(builder.buildMesh(moved, mesh, stats, 2));
    EXPECT_LT(sampleField(builder.field(), rock.tunnel), 0.0f) << "the mesher sees the tunnel too";
}

TEST(SculptProject, ADamagedLayerOpensTheProceduralTerrainAndIsKeptOnSave)
{
    const CarvedRock rock;
    QJsonObject root = QJsonDocument::fromJson(projectToBytes(rock.project, QString())).object();
    QJsonObject sculpt = root[QStringLiteral("sculpt")].toObject();
    QString data = sculpt[QStringLiteral("data")].toString();
    data[data.size() / 2] = data[data.size() / 2] == QLatin1Char('A') ? QLatin1Char('B') : QLatin1Char('A');
    sculpt[QStringLiteral("data")] = data;
    root[QStringLiteral("sculpt")] = sculpt;

    const ProjectLoad load = readProject(root, QString());
    ASSERT_TRUE(load.ok()) << "the procedural terrain still opens";
    EXPECT_TRUE(load.project->sculpt.empty());
    ASSERT_FALSE(load.warnings.empty());
    bool said = false;
    for (const Diagnostic& w : load.warnings)
        said |= w.path == QStringLiteral("sculpt.data") && w.message.contains(QStringLiteral("without its sculpted"));
    EXPECT_TRUE(said) << "a warning names sculpt.data and says the edits are not shown";

    // Saving writes the damaged layer back as it was read: nothing the artist made is lost by opening it.
    const QJsonObject saved = projectToJson(*load.project, QString());
    EXPECT_EQ(saved[QStringLiteral("sculpt")], QJsonValue(sculpt));
}

TEST(SculptLayer, AStrokesHashIsTheWholeLayersHash)
{
    SculptEdits edits = SculptEdits::of([] {
        SculptLayer layer(kLattice);
        applyDab(layer, {SculptTool::Add, 0.3f, 1.0f, 0.5f}, {glm::vec3(0.0f, 1.0f, 0.0f)}, ball);
        return layer;
    }());
    for (SculptTool tool : {SculptTool::Carve, SculptTool::Smooth, SculptTool::Add, SculptTool::Flatten}) {
        SculptLayer next = *edits.layer;
        const SculptBox box = applyDab(next, {tool, 0.25f, 0.7f, 0.5f}, {glm::vec3(0.1f, 0.98f, 0.0f)}, ball);
        edits = SculptEdits::edited(edits, std::move(next), box);
        EXPECT_EQ(edits.hash, edits.layer->contentHash());
    }
    // Carving back what was added empties blocks: they leave the hash as they leave the layer.
    SculptLayer cleared = *edits.layer;
    SculptBox all;
    for (const auto& [key, block] : edits.layer->blocks())
        for (int n = 0; n < SculptLayer::kBlockSamples; ++n) {
            const glm::ivec3 s = glm::ivec3(key[0], key[1], key[2]) * 8 + glm::ivec3(n % 8, (n / 8) % 8, n / 64);
            cleared.set(s, 0.0f);
            const glm::vec3 p = kLattice.origin + kLattice.spacing * glm::vec3(s);
            all.include({p, p});
        }
    EXPECT_TRUE(SculptEdits::edited(edits, cleared, all).empty());
}

#include "TerrainPick.h"

TEST(TerrainPick, FindsTheSurfaceUnderTheCursorWithItsNormal)
{
    const GridGeometry grid = GridGeometry::spanning(glm::ivec3(81), glm::vec3(-2.0f), glm::vec3(2.0f));
    const auto hit = pickSurface(ball, grid, glm::vec3(0.0f, 0.0f, 10.0f), glm::vec3(0.0f, 0.0f, -3.0f));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->position.z, 1.0f, 1e-3f);
    EXPECT_NEAR(hit->normal.z, 1.0f, 1e-3f);
    EXPECT_NEAR(hit->distance, 9.0f, 1e-3f);
    EXPECT_FALSE(pickSurface(ball, grid, glm::vec3(0.0f, 3.0f, 10.0f), glm::vec3(0.0f, 0.0f, -1.0f))) << "past the ball";
    EXPECT_FALSE(pickSurface(ball, grid, glm::vec3(0.0f, 0.0f, 10.0f), glm::vec3(0.0f, 0.0f, 1.0f))) << "away from it";
    // A carved layer: the ray goes into the hole.
    SculptLayer layer(SculptLattice::ofGrid(grid));
    for (int n = 0; n < 30; ++n) applyDab(layer, {SculptTool::Carve, 0.4f, 1.0f, 0.2f}, {glm::vec3(0, 0, 1)}, ball);
    const auto carved = pickSurface([&](glm::vec3 p) { return ball(p) + layer.sample(p); }, grid,
                                    glm::vec3(0.0f, 0.0f, 10.0f), glm::vec3(0.0f, 0.0f, -1.0f));
    ASSERT_TRUE(carved);
    EXPECT_LT(carved->position.z, 0.85f);
    // Rock the box cuts is hit on the face.
    const auto slab = pickSurface([](glm::vec3 p) { return 0.5f - p.y; }, grid, glm::vec3(0.0f, 0.0f, 10.0f),
                                  glm::vec3(0.0f, 0.0f, -1.0f));
    ASSERT_TRUE(slab);
    EXPECT_NEAR(slab->position.z, 2.0f, 1e-5f);
    EXPECT_EQ(slab->normal, glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(SculptBrush, ALongPathsDabsStayInPlace)
{
    // 20,000 units at a dab every 0.005: a running float sum would stall past ~2^17 steps and never end.
    float travelled = -1.0f;
    const std::vector<glm::vec3> path{glm::vec3(0.0f), glm::vec3(100.0f, 0.0f, 0.0f)};
    const auto dabs = dabsAlong(path, 0.02f, travelled);
    ASSERT_EQ(dabs.size(), 20001u);
    EXPECT_NEAR(dabs.back().x, 100.0f, 1e-3f);
    EXPECT_NEAR(dabs[10000].x, 50.0f, 1e-3f);
}

TEST(SculptBrush, ADabPastTheGridsRadiusLimitChangesNothing)
{
    SculptLayer layer(kLattice); // 0.05 a sample: 48 samples are 2.4 units
    EXPECT_FLOAT_EQ(brushRadiusLimit(kLattice), 2.4f);
    EXPECT_TRUE(applyDab(layer, {SculptTool::Add, 2.5f, 1.0f, 0.5f}, {glm::vec3(0.0f)}, ball).empty());
    EXPECT_FALSE(applyDab(layer, {SculptTool::Add, 0.3f, 1.0f, 0.5f}, {glm::vec3(0.0f, 1.0f, 0.0f)}, ball).empty());
}

TEST(SculptLayer, ATinyNegativeOffsetIsZeroAndHashesAsNone)
{
    SculptLayer a(kLattice), b(kLattice);
    a.set({1, 1, 1}, 1.0f);
    b.set({1, 1, 1}, 1.0f);
    b.set({2, 1, 1}, -1e-9f); // rounds to -0 as a half
    EXPECT_FALSE(std::signbit(b.at({2, 1, 1})));
    EXPECT_TRUE(a == b);
    EXPECT_EQ(a.contentHash(), b.contentHash());
}

// The offsets are decoded on every core, a chunk of blocks at a time: a damaged file still names its first
// damaged block, whichever thread finds one first, and a key out of order is named too.
TEST(SculptLayerJson, TheFirstDamagedBlockIsNamed)
{
    constexpr int n = 2000; // several chunks of 256
    auto layerData = [](const std::vector<std::pair<int, uint16_t>>& damage, int swapped) {
        QByteArray raw(qsizetype(n) * (12 + 1024), '\0');
        for (int b = 0; b < n; ++b) {
            const int key = b == swapped ? b + 1 : b == swapped + 1 ? b - 1 : b;
            qToLittleEndian<qint32>(key, raw.data() + b * 12); // (key, 0, 0): increasing in x
        }
        char* high = raw.data() + qsizetype(n) * 12 + qsizetype(n) * 512;
        for (auto [block, half] : damage) {
            raw.data()[qsizetype(n) * 12 + qsizetype(block) * 512 + 5] = char(half & 0xff);
            high[qsizetype(block) * 512 + 5] = char(half >> 8);
        }
        QJsonObject o = sculptLayerToJson(SculptLayer(kLattice));
        o[QStringLiteral("blocks")] = n;
        o[QStringLiteral("data")] = QString::fromLatin1(qCompress(raw).toBase64());
        return o;
    };
    auto messageOf = [](const QJsonObject& o) {
        std::vector<Diagnostic> errors;
        EXPECT_FALSE(sculptLayerFromJson(o, QStringLiteral("sculpt"), errors));
        return errors.empty() ? QString() : errors.back().path + QStringLiteral(": ") + errors.back().message;
    };
    // Infinity at the end of the first chunk, NaN at the start of the second (decoded at the same time by
    // two threads) and further on: block 255 is the first, whichever thread finds damage first.
    for (int run = 0; run < 20; ++run) {
        const QString offsets = messageOf(layerData({{1700, 0x7c00}, {256, 0x7e00}, {255, 0x7c00}, {1100, 0x7e00}}, -5));
        ASSERT_TRUE(offsets.contains(QStringLiteral("sculpt.data: damaged: block 255 of 2000 holds an offset")))
            << offsets.toStdString();
    }
    const QString order = messageOf(layerData({}, 900));
    EXPECT_TRUE(order.contains(QStringLiteral("block 901 of 2000 is out of order"))) << order.toStdString();
    // A damaged offset before a key out of order is the first damage; after it, the key is.
    const QString before = messageOf(layerData({{5, 0x7c00}}, 900));
    EXPECT_TRUE(before.contains(QStringLiteral("block 5 of 2000 holds an offset"))) << before.toStdString();
    const QString after = messageOf(layerData({{1500, 0x7c00}}, 900));
    EXPECT_TRUE(after.contains(QStringLiteral("block 901 of 2000 is out of order"))) << after.toStdString();
    // Undamaged, the same data reads.
    std::vector<Diagnostic> errors;
    const auto read = sculptLayerFromJson(layerData({{700, 0x3c00}}, -5), QStringLiteral("sculpt"), errors);
    ASSERT_TRUE(read) << (errors.empty() ? "" : errors.back().message.toStdString());
    // Its one block with an offset; the blocks of zeros are dropped as they are read.
    ASSERT_EQ(read->blocks().size(), 1u);
    EXPECT_EQ(read->blocks().begin()->first, (SculptLayer::BlockKey{700, 0, 0}));
}

TEST(SculptLayerJson, HostileCountsAndKeysAreRefused)
{
    std::vector<Diagnostic> errors;
    // A block key of INT_MIN (std::abs of it is undefined): outside any grid.
    QByteArray raw(12 + 1024, '\0');
    qToLittleEndian<qint32>(std::numeric_limits<qint32>::min(), raw.data());
    QJsonObject o = sculptLayerToJson(SculptLayer(kLattice));
    o[QStringLiteral("blocks")] = 1;
    o[QStringLiteral("data")] = QString::fromLatin1(qCompress(raw).toBase64());
    EXPECT_FALSE(sculptLayerFromJson(o, QStringLiteral("sculpt"), errors));
    ASSERT_FALSE(errors.empty());
    EXPECT_TRUE(errors.back().message.contains(QStringLiteral("outside any grid"))) << errors.back().message.toStdString();
    // A tiny payload claiming 400,000 blocks is refused before inflating (no 400 MiB asked for).
    QByteArray lie = qCompress(QByteArray(16, '\0'));
    qToBigEndian<quint32>(quint32(400000) * (12 + 1024), lie.data());
    o[QStringLiteral("blocks")] = 400000;
    o[QStringLiteral("data")] = QString::fromLatin1(lie.toBase64());
    errors.clear();
    EXPECT_FALSE(sculptLayerFromJson(o, QStringLiteral("sculpt"), errors));
    ASSERT_FALSE(errors.empty());
    EXPECT_TRUE(errors.back().message.startsWith(QStringLiteral("damaged"))) << errors.back().message.toStdString();
}

#include "SculptScript.h"

TEST(SculptScript, StrokesTheProjectCannotTakeAreRefusedByPath)
{
    Project p = Project::defaults(); // its grid: 0.0208 a sample, a radius limit of 1.0
    std::vector<Diagnostic> errors;
    const auto strokes = parseStrokes(R"({ "strokes": [
        { "tool": "add", "radius": 2.5, "path": [[0, 0, 0]] },
        { "tool": "carve", "radius": 0.3, "path": [[0, 0, 0], [900, 0, 0]] } ] })",
                                      errors);
    ASSERT_TRUE(errors.empty());
    EXPECT_EQ(applyStrokes(p, strokes, errors), 0);
    EXPECT_TRUE(p.sculpt.empty()) << "nothing applied";
    QStringList said;
    for (const Diagnostic& d : errors) said << d.toString();
    const QString all = said.join(QLatin1Char('\n'));
    EXPECT_TRUE(all.contains(QStringLiteral("strokes[0].radius: at most 1 on this project's grid"))) << all.toStdString();
    EXPECT_TRUE(all.contains(QStringLiteral("strokes[1].path[1]: outside the grid"))) << all.toStdString();
}

// A layer read from a file is written back as the file held it, not compressed again (a save or an export
// of a large sculpted project would spend most of its time there); a layer changed since is encoded anew.
TEST(SculptProject, AReadLayerIsWrittenBackAsReadAndAChangedOneAnew)
{
    Project p = Project::defaults();
    SculptLayer layer(SculptLattice::ofGrid(GridGeometry::fromSettings(p.grid)));
    for (int i = 0; i < 40; ++i) layer.set({10 + i, 100, 20}, 0.125f * float(i % 7));
    // The file's data compressed at zlib's level 9, which the writer (level 6) would not write.
    QJsonObject json = sculptLayerToJson(layer);
    const QByteArray raw = qUncompress(QByteArray::fromBase64(json.value(QStringLiteral("data")).toString().toLatin1()));
    const QString level9 = QString::fromLatin1(qCompress(raw, 9).toBase64());
    ASSERT_NE(level9, json.value(QStringLiteral("data")).toString());
    json.insert(QStringLiteral("data"), level9);
    p.sculpt = SculptEdits::of(layer);
    QJsonObject root = QJsonDocument::fromJson(projectToBytes(p, QString())).object();
    root.insert(QStringLiteral("sculpt"), json);

    const ProjectLoad read = parseProject(QJsonDocument(root).toJson(), QString());
    ASSERT_TRUE(read.ok());
    ASSERT_TRUE(read.project->sculpt == p.sculpt);
    const QJsonObject written = QJsonDocument::fromJson(projectToBytes(*read.project, QString())).object();
    EXPECT_EQ(written.value(QStringLiteral("sculpt")).toObject().value(QStringLiteral("data")).toString(), level9);

    // A stroke later: the new layer's own data, which reads back as it.
    SculptLayer changed = *read.project->sculpt.layer;
    changed.set({12, 100, 20}, -1.0f);
    Project next = *read.project;
    next.sculpt = SculptEdits::of(changed);
    const QByteArray bytes = projectToBytes(next, QString());
    const QJsonObject nextJson = QJsonDocument::fromJson(bytes).object();
    EXPECT_NE(nextJson.value(QStringLiteral("sculpt")).toObject().value(QStringLiteral("data")).toString(), level9);
    const ProjectLoad again = parseProject(bytes, QString());
    ASSERT_TRUE(again.ok());
    EXPECT_TRUE(again.project->sculpt == next.sculpt);
}
