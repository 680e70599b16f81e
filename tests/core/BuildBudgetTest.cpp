// The memory budget of a terrain build (core/BuildBudget.h): its default, its setting, and the three
// checks that stop a build before the memory they guard is taken.
#include "BuildBudget.h"
#include "MarchingCubesMesher.h"
#include "ProjectFile.h"
#include "TerrainBuilder.h"

#include <gtest/gtest.h>

#include <QFile>

namespace strata {
namespace {

Project bundled(const char* name, const QStringList& overrides = {})
{
    const ProjectLoad r = loadProject(
        QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/%1.strata.json").arg(QLatin1String(name)),
        overrides);
    EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front().toString().toStdString());
    return r.project.value_or(Project{});
}

// The bundled rock with its finest octave made finer than the voxels and strong: a small file whose mesh
// has surface in nearly every cell (the tester's "high-frequency noise" project).
const QStringList kHighFrequency = {QStringLiteral("density.octaves[4].frequency=40"),
                                    QStringLiteral("density.octaves[4].amplitude=6")};

TEST(BuildBudget, TheDefaultIsAQuarterOfTheMachinesMemory)
{
    QFile meminfo(QStringLiteral("/proc/meminfo"));
    ASSERT_TRUE(meminfo.open(QIODevice::ReadOnly));
    const QByteArray first = meminfo.readLine(); // "MemTotal:       24612345 kB"
    ASSERT_TRUE(first.startsWith("MemTotal:"));
    double totalBytes = first.mid(9).trimmed().split(' ').first().toDouble() * 1024.0;
    QFile group(QStringLiteral("/sys/fs/cgroup/memory.max")); // a container's limit, when lower
    if (group.open(QIODevice::ReadOnly)) {
        bool limited = false;
        const double limit = group.readLine().trimmed().toDouble(&limited);
        if (limited && limit < totalBytes) totalBytes = limit;
    }
    if (qEnvironmentVariableIsSet("STRATA_MEMORY_BUDGET")) GTEST_SKIP() << "the environment sets the budget";
    // MemTotal leaves out what the kernel reserved: a little below the physical pages.
    EXPECT_NEAR(defaultBuildBudgetBytes(), totalBytes / 4.0, totalBytes / 4.0 * 0.05);
    setBuildBudgetBytes(0);
    EXPECT_EQ(buildBudgetBytes(), defaultBuildBudgetBytes()) << "nothing set: the default";
    setBuildBudgetBytes(3.0 * 1024 * 1024 * 1024);
    EXPECT_EQ(buildBudgetBytes(), 3.0 * 1024 * 1024 * 1024);
    setBuildBudgetBytes(0);
}

TEST(BuildBudget, SizesAreReadWithBinaryUnitsAndBadOnesNamed)
{
    QString error;
    EXPECT_EQ(parseByteSize(QStringLiteral("6GiB"), error), 6.0 * 1024 * 1024 * 1024);
    EXPECT_EQ(parseByteSize(QStringLiteral("512 MiB"), error), 512.0 * 1024 * 1024);
    EXPECT_EQ(parseByteSize(QStringLiteral("2G"), error), 2.0 * 1024 * 1024 * 1024);
    EXPECT_EQ(parseByteSize(QStringLiteral("1.5e9"), error), 1.5e9);
    EXPECT_FALSE(parseByteSize(QStringLiteral("lots"), error));
    EXPECT_TRUE(error.contains(QLatin1String("'lots' is not a size"))) << error.toStdString();
    EXPECT_FALSE(parseByteSize(QStringLiteral("1KiB"), error)) << "a budget no build fits is refused";
    EXPECT_TRUE(error.contains(QLatin1String("at least 16 MiB"))) << error.toStdString();
    EXPECT_FALSE(parseByteSize(QStringLiteral("-3G"), error));
    EXPECT_EQ(formatBytes(1536.0 * 1024 * 1024), QStringLiteral("1.5 GiB"));
}

TEST(BuildBudget, TheEstimateIsCloseToTheMeshItPredicts)
{
    const Project p = bundled("cascades");
    Mesh m;
    TerrainBuilder().build(p, m, 2);
    const MeshEstimate e = estimateMesh(DensityKernel(p.density), GridGeometry::fromSettings(p.grid), 2);
    EXPECT_NEAR(e.triangles, double(m.triangleCount()), 0.15 * double(m.triangleCount()));
    EXPECT_NEAR(e.vertices, double(m.vertexCount()), 0.15 * double(m.vertexCount()));
}

TEST(BuildBudget, TheBundledProjectsFitTheSmallestUsefulBudget)
{
    for (const char* name : {"cascades", "sphere", "terrain", "torus"}) {
        const Project p = bundled(name);
        EXPECT_FALSE(checkBuildBudget(p, DensityKernel(p.density), 512.0 * 1024 * 1024)) << name;
    }
}

TEST(BuildBudget, AHighFrequencyProjectIsRefusedBeforeAnySampleNamingTheOctave)
{
    const Project p = bundled("cascades", kHighFrequency + QStringList{QStringLiteral("grid.voxelsPerBlock=96")});
    TerrainBuilder builder;
    builder.setBudgetBytes(1024.0 * 1024 * 1024);
    Mesh m;
    TerrainBuildStats stats;
    EXPECT_FALSE(builder.buildMesh(p, m, stats, 2));
    EXPECT_TRUE(m.empty());
    EXPECT_EQ(stats.densityMs, 0.0) << "refused before sampling";
    const std::string message = stats.error.toStdString();
    EXPECT_NE(message.find("the mesh would hold about"), std::string::npos) << message;
    EXPECT_NE(message.find("density.octaves[4].frequency = 40"), std::string::npos) << message;
    EXPECT_NE(message.find("grid.voxelsPerBlock = 96"), std::string::npos) << message;
    EXPECT_NE(message.find("--memory-budget"), std::string::npos) << message;
}

TEST(BuildBudget, MillionsOfTinyBlocksAreRefusedForTheirScratch)
{
    const Project p = bundled("cascades", {QStringLiteral("grid.blocksX=256"), QStringLiteral("grid.blocksY=256"),
                                           QStringLiteral("grid.blocksZ=256"), QStringLiteral("grid.voxelsPerBlock=2")});
    TerrainBuilder builder;
    builder.setBudgetBytes(8.0 * 1024 * 1024 * 1024);
    Mesh m;
    TerrainBuildStats stats;
    EXPECT_FALSE(builder.buildMesh(p, m, stats, 2));
    EXPECT_EQ(stats.densityMs, 0.0) << "refused before sampling";
    const std::string message = stats.error.toStdString();
    EXPECT_NE(message.find("before its first triangle"), std::string::npos) << message;
    EXPECT_NE(message.find("raise grid.voxelsPerBlock"), std::string::npos) << message;
}

TEST(BuildBudget, TheMesherStopsAtItsBudgetAndKeepsNothing)
{
    // The estimate lets this one through (the budget is given to the mesher alone): the running check
    // must still stop it, within a slice of the budget.
    const Project p = bundled("cascades");
    TerrainBuilder full;
    Mesh reference;
    full.build(p, reference, 2);
    const double meshBytes = double(reference.vertexCount()) * kBuildBytesPerVertex +
                             double(reference.triangleCount()) * kBuildBytesPerTriangle;

    MarchingCubesMesher mesher;
    Mesh out;
    MeshOptions options;
    options.threads = 2;
    options.blockCells = p.grid.voxelsPerBlock;
    options.budgetBytes = meshBytes / 2;
    const MeshStats stats = mesher.meshInto(full.field(), options, out);
    EXPECT_TRUE(stats.overBudget);
    EXPECT_TRUE(out.empty());
    EXPECT_LT(stats.fractionAtStop, 1.0);
    EXPECT_GT(stats.trianglesAtStop, reference.triangleCount() / 4);
    EXPECT_LT(stats.trianglesAtStop, reference.triangleCount());

    // Blocks hold the vertices on their seams twice (their own and their neighbours'), which the budget
    // counts: what they are while meshing is what the memory holds.
    options.budgetBytes = meshBytes * 1.25;
    const MeshStats fits = mesher.meshInto(full.field(), options, out);
    EXPECT_FALSE(fits.overBudget);
    EXPECT_EQ(out.triangleCount(), reference.triangleCount());
}

TEST(BuildBudget, ARefusedBuildSaysWhyAndTheNextOneWorks)
{
    TerrainBuilder builder;
    builder.setBudgetBytes(64.0 * 1024 * 1024);
    Mesh m;
    TerrainBuildStats stats;
    EXPECT_FALSE(builder.buildMesh(bundled("cascades"), m, stats, 2));
    EXPECT_FALSE(stats.error.isEmpty());
    builder.setBudgetBytes(0);
    EXPECT_TRUE(builder.buildMesh(bundled("cascades"), m, stats, 2));
    EXPECT_TRUE(stats.error.isEmpty()) << stats.error.toStdString();
    EXPECT_GT(m.triangleCount(), 100000u);
}

} // namespace
} // namespace strata
