#include "BuildBudget.h"

#include "MarchingCubesTables.h"
#include "ParallelFor.h"

#include <QFile>
#include <QRegularExpression>
#include <QStringList>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <unistd.h>

namespace strata {
namespace {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

std::atomic<double>& budgetSetting()
{
    static std::atomic<double> bytes{0.0};
    return bytes;
}

double environmentBudget()
{
    static const double fromEnvironment = [] {
        const char* text = std::getenv("STRATA_MEMORY_BUDGET");
        if (!text || !*text) return 0.0;
        QString error;
        const auto bytes = parseByteSize(QString::fromLocal8Bit(text), error);
        return bytes ? *bytes : 0.0; // malformed: memoryBudgetEnvironmentProblem() says so
    }();
    return fromEnvironment;
}

uint64_t splitmix64(uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

QString gridDescription(const GridSettings& g)
{
    return QStringLiteral("grid.blocksX/Y/Z = %1 x %2 x %3, grid.voxelsPerBlock = %4")
        .arg(g.blocksX)
        .arg(g.blocksY)
        .arg(g.blocksZ)
        .arg(g.voxelsPerBlock);
}

// The density octaves whose noise is finer than two voxels: with any amplitude they put surface in
// nearly every cell, which is what makes a small file a huge mesh.
QStringList fineOctaves(const Project& p)
{
    const GridGeometry g = GridGeometry::fromSettings(p.grid);
    const float voxel = std::min({g.spacing.x, g.spacing.y, g.spacing.z});
    QStringList names;
    for (size_t i = 0; i < p.density.octaves.size(); ++i) {
        const NoiseOctave& o = p.density.octaves[i];
        if (o.frequency <= 0.0f || o.amplitude == 0.0f) continue;
        // A noise volume has 16 texels per unit of its coordinate, which is the position times frequency.
        const double texelInVoxels = 1.0 / (16.0 * double(o.frequency) * double(voxel));
        if (texelInVoxels < 2.0)
            names << QStringLiteral("density.octaves[%1].frequency = %2 (a noise texel is %3 voxels)")
                         .arg(i)
                         .arg(double(o.frequency))
                         .arg(texelInVoxels, 0, 'g', 2);
    }
    return names;
}

QString budgetSource()
{
    return QStringLiteral("the memory budget is %1 (--memory-budget, STRATA_MEMORY_BUDGET or the studio's "
                          "Edit > Memory Budget change it)")
        .arg(formatBytes(buildBudgetBytes()));
}

QString driversOfMeshSize(const Project& p)
{
    QString drivers = QStringLiteral("its size follows the grid's resolution (%1)").arg(gridDescription(p.grid));
    const QStringList fine = fineOctaves(p);
    if (!fine.isEmpty())
        drivers += QStringLiteral(" and noise finer than the voxels: ") + fine.join(QStringLiteral(", "));
    return drivers;
}

} // namespace

double physicalMemoryBytes()
{
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
    double bytes = pages > 0 && pageSize > 0 ? double(pages) * double(pageSize) : 0.0;
    // In a container or a CI job the memory this process may use is its control group's limit, not the
    // host's: past it the kernel kills, where a budget would have refused.
    for (const char* limitFile : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
        QFile f(QString::fromLatin1(limitFile));
        if (!f.open(QIODevice::ReadOnly)) continue;
        bool ok = false;
        const double limit = f.readLine().trimmed().toDouble(&ok); // "max" when unlimited: not a number
        if (ok && limit > 0 && (bytes == 0 || limit < bytes)) bytes = limit;
    }
    return bytes;
}

std::optional<QString> memoryBudgetEnvironmentProblem()
{
    const QByteArray text = qgetenv("STRATA_MEMORY_BUDGET");
    if (text.isEmpty()) return std::nullopt;
    QString error;
    if (parseByteSize(QString::fromLocal8Bit(text), error)) return std::nullopt;
    return QStringLiteral("STRATA_MEMORY_BUDGET: %1").arg(error);
}

double defaultBuildBudgetBytes()
{
    const double physical = physicalMemoryBytes();
    return physical > 0 ? physical / 4.0 : 2.0 * kGiB;
}

double buildBudgetBytes()
{
    const double set = budgetSetting().load(std::memory_order_relaxed);
    if (set > 0) return set;
    const double environment = environmentBudget();
    return environment > 0 ? environment : defaultBuildBudgetBytes();
}

void setBuildBudgetBytes(double bytes)
{
    budgetSetting().store(bytes > 0 ? bytes : 0.0, std::memory_order_relaxed);
}

std::optional<double> parseByteSize(const QString& text, QString& error)
{
    static const QRegularExpression form(
        QStringLiteral(R"(^\s*([0-9]*\.?[0-9]+(?:[eE][+-]?[0-9]+)?)\s*([kKmMgGtT]?)(i?[bB])?\s*$)"));
    const QRegularExpressionMatch m = form.match(text);
    if (!m.hasMatch()) {
        error = QStringLiteral("'%1' is not a size (expected a number with an optional unit: 512MiB, 6GiB, "
                               "2G, 1.5e9)")
                    .arg(text);
        return std::nullopt;
    }
    double bytes = m.captured(1).toDouble();
    const QString unit = m.captured(2).toUpper();
    const int power = unit.isEmpty() ? 0 : int(QStringLiteral("KMGT").indexOf(unit)) + 1;
    bytes *= std::pow(1024.0, power);
    constexpr double kSmallest = 16.0 * 1024 * 1024;
    if (!(bytes >= kSmallest) || !std::isfinite(bytes)) {
        error = QStringLiteral("'%1' is too small a memory budget (at least 16 MiB)").arg(text);
        return std::nullopt;
    }
    return bytes;
}

QString formatBytes(double bytes)
{
    const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
    int u = 0;
    while (bytes >= 1024.0 && u < 4) {
        bytes /= 1024.0;
        ++u;
    }
    // One decimal where it says something: "1.5 GiB", but "64 MiB" and "512 MiB".
    const bool whole = u == 0 || bytes >= 100 || std::abs(bytes - std::round(bytes)) < 0.05;
    return QStringLiteral("%1 %2").arg(bytes, 0, 'f', whole ? 0 : 1).arg(QLatin1String(units[u]));
}

double gridFixedBytes(const GridSettings& g)
{
    const GridGeometry geometry = GridGeometry::fromSettings(g);
    const double samples = double(geometry.pointCount());
    const double n = double(g.voxelsPerBlock) + 1.0;
    const double blocks = double(g.blocksX) * double(g.blocksY) * double(g.blocksZ);
    // Per block: row spans (12 B per row of samples), edge caches for two x and two y slices and one z
    // slice (4 B per slot, about n^2 slots each) and the list of the slots set.
    const double perBlock = kBlockBookkeepingBytes + n * n * (12.0 + 5.0 * 4.0 + 16.0);
    return samples * 4.0 * (1.0 + 1.0 / 64.0) + blocks * perBlock;
}

double worstCaseMeshBytes(const GridSettings& g)
{
    const double cells = double(g.blocksX) * double(g.blocksY) * double(g.blocksZ) *
                         std::pow(double(g.voxelsPerBlock), 3.0);
    return cells * (kMaxVerticesPerCell * kBuildBytesPerVertex + kMaxTrianglesPerCell * kBuildBytesPerTriangle);
    static_assert(kMaxTrianglesPerCell == mc::kMaxTriangles);
}

MeshEstimate estimateMesh(const DensityKernel& density, const GridGeometry& geometry, int threads, size_t probes)
{
    const glm::ivec3 cells = geometry.cells();
    if (cells.x < 1 || cells.y < 1 || cells.z < 1 || probes == 0) return {};
    constexpr size_t kChunk = 1024;
    const size_t chunks = (probes + kChunk - 1) / kChunk;
    std::vector<double> vertices(chunks, 0.0), triangles(chunks, 0.0);
    parallelFor(chunks, threads, [&](size_t c) {
        const size_t end = std::min(probes, (c + 1) * kChunk);
        for (size_t s = c * kChunk; s < end; ++s) {
            const uint64_t r = splitmix64(s);
            const glm::ivec3 cell(int(uint32_t(r) % uint32_t(cells.x)), int(uint32_t(r >> 32) % uint32_t(cells.y)),
                                  int(uint32_t(splitmix64(r)) % uint32_t(cells.z)));
            float corner[8];
            unsigned mcCase = 0;
            for (int k = 0; k < 8; ++k) {
                const auto& o = mc::kCornerOffset[size_t(k)];
                corner[k] = density(geometry.position(cell.x + o[0], cell.y + o[1], cell.z + o[2]));
                mcCase |= unsigned(corner[k] > 0.0f) << k;
            }
            triangles[c] += mc::kTables.triangleCount[mcCase];
            // The edges from the lower corner along +x, +y, +z are the ones this cell owns.
            for (int e = 0; e < 12; ++e) {
                const mc::CellEdge& ce = mc::kCellEdge[size_t(e)];
                if (ce.dx != 0 || ce.dy != 0 || ce.dz != 0) continue;
                const int a = mc::kEdgeCorners[size_t(e)][0], b = mc::kEdgeCorners[size_t(e)][1];
                if ((corner[a] > 0.0f) != (corner[b] > 0.0f)) vertices[c] += 1.0;
            }
        }
    });
    MeshEstimate e;
    for (size_t c = 0; c < chunks; ++c) {
        e.vertices += vertices[c];
        e.triangles += triangles[c];
    }
    const double scale = double(cells.x) * double(cells.y) * double(cells.z) / double(probes);
    e.vertices *= scale;
    e.triangles *= scale;
    return e;
}

std::optional<QString> checkBuildBudget(const Project& p, const DensityKernel& density, double budget, int threads)
{
    const GridSettings& g = p.grid;
    const GridGeometry geometry = GridGeometry::fromSettings(g);
    const double fixed = gridFixedBytes(g);
    if (fixed > budget) {
        const double samples = double(geometry.pointCount()) * 4.0;
        const double blocks = double(g.blocksX) * double(g.blocksY) * double(g.blocksZ);
        const QString remedy = fixed - samples > samples
                                   ? QStringLiteral("raise grid.voxelsPerBlock: fewer, larger blocks carry less "
                                                    "scratch")
                                   : QStringLiteral("lower grid.voxelsPerBlock or the block counts");
        return QStringLiteral("grid: the build needs %1 before its first triangle (%2 for %3 density samples, "
                              "%4 of mesher scratch for %5 blocks; %6); %7; %8")
            .arg(formatBytes(fixed), formatBytes(samples))
            .arg(double(geometry.pointCount()), 0, 'g', 4)
            .arg(formatBytes(fixed - samples))
            .arg(blocks, 0, 'g', 6)
            .arg(gridDescription(g), budgetSource(), remedy);
    }
    if (fixed + worstCaseMeshBytes(g) <= budget) return std::nullopt;
    const MeshEstimate e = estimateMesh(density, geometry, threads);
    // The estimate samples a few thousand cells: allow for its error rather than refuse a build that fits.
    if (fixed + e.bytes() * 0.9 <= budget) return std::nullopt;
    return QStringLiteral("the mesh would hold about %1 million triangles and need about %2 with the samples "
                          "(estimated from the density at random cells, before any was built); %3; %4")
        .arg(e.triangles / 1e6, 0, 'f', 1)
        .arg(formatBytes(fixed + e.bytes()), budgetSource(), driversOfMeshSize(p));
}

QString meshOverBudgetMessage(const Project& p, double budget, size_t triangles, double fraction)
{
    (void)budget;
    return QStringLiteral("the mesh passed the memory budget with %1 million triangles after %2% of the grid "
                          "(stopped there); %3; %4")
        .arg(double(triangles) / 1e6, 0, 'f', 1)
        .arg(fraction * 100.0, 0, 'f', 0)
        .arg(budgetSource(), driversOfMeshSize(p));
}

} // namespace strata
