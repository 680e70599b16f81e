#include "DensitySimdKernel.h"

#include "DensitySimdTargets.h"

#include <algorithm>
#include <cassert>

namespace strata {
namespace {

const simd::DensityEntryPoints& entryPoints(SimdTarget target)
{
#ifdef STRATA_SIMD_HAVE_AVX2_UNIT
    if (target == SimdTarget::Avx2) return simd::kAvx2EntryPoints;
#endif
    (void)target;
    return simd::kBaselineEntryPoints;
}

// The layout DensitySimdTargets.h describes: per volume, channel, z and y, a row of x = 0..15 and then
// the first kNoiseRowWindow texels again.
std::shared_ptr<const std::vector<float>> makeNoiseRows(const NoiseVolumes& noise)
{
    constexpr int kSide = NoiseVolumes::kSide;
    static_assert(kSide == 16, "the SIMD program's index arithmetic assumes 16^3 volumes");
    const size_t perVolume = size_t(simd::kNoiseRowsPerVolume) * simd::kNoiseRowStride;
    auto rows = std::make_shared<std::vector<float>>(perVolume * NoiseVolumes::kVolumes);
    for (int v = 0; v < NoiseVolumes::kVolumes; ++v)
        for (int c = 0; c < 4; ++c)
            for (int z = 0; z < kSide; ++z)
                for (int y = 0; y < kSide; ++y) {
                    float* row = rows->data() + perVolume * size_t(v) + size_t(simd::noiseRowIndex(c, z, y));
                    for (int x = 0; x < simd::kNoiseRowStride; ++x)
                        row[x] = noise.texels(v)[((z * kSide + y) * kSide + x % kSide) * 4 + c];
                }
    return rows;
}

simd::DensityInputs inputs(const DensityUniforms& u, const NoiseVolumes& noise,
                           const std::vector<float>* rows)
{
    simd::DensityInputs in{&u, {}, {}};
    const size_t perVolume = size_t(simd::kNoiseRowsPerVolume) * simd::kNoiseRowStride;
    for (int v = 0; v < STRATA_NOISE_VOLUMES; ++v) {
        in.noise[v] = noise.texels(v);
        in.noiseRows[v] = rows ? rows->data() + perVolume * size_t(v) : nullptr;
    }
    return in;
}

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "points() reads positions as packed x, y, z floats");

} // namespace

bool DensitySimdKernel::supported(SimdTarget target)
{
    if (target == SimdTarget::Baseline) return true;
#ifdef STRATA_SIMD_HAVE_AVX2_UNIT
    static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return avx2;
#else
    return false;
#endif
}

SimdTarget DensitySimdKernel::best()
{
    return supported(SimdTarget::Avx2) ? SimdTarget::Avx2 : SimdTarget::Baseline;
}

const char* DensitySimdKernel::name(SimdTarget target)
{
    return target == SimdTarget::Avx2 ? "avx2" : "baseline";
}

DensitySimdKernel::DensitySimdKernel(const DensityKernel& reference)
    : DensitySimdKernel(reference, best())
{
}

DensitySimdKernel::DensitySimdKernel(const DensityKernel& reference, SimdTarget target)
    : uniforms_(reference.uniforms())
    , noise_(reference.sharedNoise())
    , entry_(&entryPoints(supported(target) ? target : SimdTarget::Baseline))
    , target_(supported(target) ? target : SimdTarget::Baseline)
{
    if (target_ == SimdTarget::Avx2) noiseRows_ = makeNoiseRows(*noise_);
    assert(supported(target) && "DensitySimdKernel: this CPU does not run the requested target");
}

void DensitySimdKernel::row(glm::vec3 start, float dx, int count, float* out) const
{
    entry_->row(inputs(uniforms_, *noise_, noiseRows_.get()), start.x, dx, start.y, start.z, count, out);
}

void DensitySimdKernel::points(std::span<const glm::vec3> points, std::span<float> out) const
{
    assert(points.size() == out.size() && "DensitySimdKernel::points: one output per point");
    constexpr size_t kChunk = size_t(1) << 30; // the entry point counts in int
    for (size_t first = 0; first < points.size(); first += kChunk) {
        const size_t n = std::min(kChunk, points.size() - first);
        entry_->points(inputs(uniforms_, *noise_, noiseRows_.get()), &points[first].x, int(n),
                       out.data() + first);
    }
}

} // namespace strata
