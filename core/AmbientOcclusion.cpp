#include "AmbientOcclusion.h"

#include "DensityEvaluation.h"
#include "ParallelFor.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace strata {
namespace {
constexpr int kShortSamples = AoRayPlan::kShortSamples;
constexpr int kLongSamples = AoRayPlan::kLongSamples;
constexpr int kLongRangeStride = AoRayPlan::kLongRangeStride;

ScalarField subsample(const ScalarField& f, int stride)
{
    GridGeometry g = f.geometry;
    g.points = (g.points - 1) / stride + 1;
    g.spacing *= float(stride);
    ScalarField c;
    c.resize(g);
    for (int k = 0; k < g.points.z; ++k)
        for (int j = 0; j < g.points.y; ++j)
            for (int i = 0; i < g.points.x; ++i)
                c.values[c.index(i, j, k)] = f.at(i * stride, j * stride, k * stride);
    return c;
}
} // namespace

AoRayPlan aoRayPlan(const AoSettings& s, float voxel)
{
    AoRayPlan plan;
    plan.start = AoRayPlan::kStartOffsetVoxels * voxel;
    plan.shortReach = std::max(s.shortRange * voxel, plan.start);
    plan.longReach = std::max(s.longRange, plan.shortReach);
    return plan;
}

std::vector<glm::vec3> aoDirections(int n)
{
    std::vector<glm::vec3> dirs;
    dirs.reserve(size_t(n));
    const float golden = float(M_PI) * (3.0f - std::sqrt(5.0f));
    for (int i = 0; i < n; ++i) {
        const float y = 1.0f - (float(i) + 0.5f) * 2.0f / float(n);
        const float r = std::sqrt(std::max(0.0f, 1.0f - y * y));
        const float phi = golden * float(i);
        dirs.emplace_back(r * std::cos(phi), y, r * std::sin(phi));
    }
    return dirs;
}

void computeAmbientOcclusion(const ScalarField& field, const AoSettings& s, Mesh& mesh, int threads,
                             const CancelFlag* cancel)
{
    mesh.ao.assign(mesh.vertexCount(), 1.0f);
    if (s.strength <= 0.0f || s.rays <= 0 || mesh.vertexCount() == 0) return;
    const std::vector<glm::vec3> dirs = aoDirections(s.rays);
    const float voxel =
        std::min({field.geometry.spacing.x, field.geometry.spacing.y, field.geometry.spacing.z});
    const AoRayPlan plan = aoRayPlan(s, voxel);
    const float start = plan.start, shortReach = plan.shortReach, longReach = plan.longReach;
    const ScalarField coarse = subsample(field, kLongRangeStride);
    constexpr size_t kChunk = 1024;
    const size_t chunks = (mesh.vertexCount() + kChunk - 1) / kChunk;
    parallelFor(
        chunks, threads,
        [&](size_t c) {
            const size_t end = std::min(mesh.vertexCount(), (c + 1) * kChunk);
            for (size_t v = c * kChunk; v < end; ++v) {
                const glm::vec3 p = mesh.positions[v];
                const glm::vec3 n = mesh.normals[v];
                int open = 0, counted = 0;
                for (const glm::vec3& d : dirs) {
                    // Rays into the rock are blocked by definition; count only the hemisphere above.
                    if (glm::dot(d, n) <= 0.0f) continue;
                    ++counted;
                    // A ray that leaves the volume escapes (the volume is convex: it never comes back).
                    bool blocked = false, escaped = false;
                    for (int i = 0; i < kShortSamples && !blocked && !escaped; ++i) {
                        const float t = start + (shortReach - start) * float(i + 1) / float(kShortSamples);
                        const glm::vec3 q = p + d * t;
                        escaped = !insideGrid(field.geometry, q);
                        blocked = !escaped && sampleField(field, q) > 0.0f;
                    }
                    for (int i = 0; i < kLongSamples && !blocked && !escaped; ++i) {
                        const float t =
                            shortReach + (longReach - shortReach) * float(i + 1) / float(kLongSamples);
                        const glm::vec3 q = p + d * t;
                        escaped = !insideGrid(field.geometry, q);
                        blocked = !escaped && sampleField(coarse, q) > 0.0f;
                    }
                    open += blocked ? 0 : 1;
                }
                const float openness = counted > 0 ? float(open) / float(counted) : 1.0f;
                mesh.ao[v] = 1.0f - s.strength * (1.0f - openness);
            }
        },
        cancel);
}

} // namespace strata
