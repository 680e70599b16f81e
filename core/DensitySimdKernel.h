#pragma once
// The density function eight samples at a time: shaders/density.glsl compiled a second time against an
// 8-lane prelude (GlslPreludeSimd.h), for sampling grids. The scalar DensityKernel it is made from stays
// the reference and serves single points; the two agree to the tolerance tests/core/DensitySimdTest.cpp
// states (libm's sin, cos and pow against polynomials, FMA contraction under AVX2).
//
// Two builds of the same program, chosen at run time: AVX2 + FMA where the CPU has them (one register per
// eight lanes, noise windows looked up in registers), else the build's baseline (x86-64-v2: two SSE
// registers). Both gather each lane's noise texels where lanes are not neighbours. docs/benchmarks.md
// argues the choice and has the numbers.

#include "DensityKernel.h"

#include <glm/vec3.hpp>

#include <memory>
#include <span>
#include <vector>

namespace strata {

namespace simd {
struct DensityEntryPoints;
}

enum class SimdTarget { Baseline, Avx2 };

class DensitySimdKernel {
public:
    static constexpr int kLanes = 8;

    // The fastest target this CPU runs.
    explicit DensitySimdKernel(const DensityKernel& reference);
    // A given target, which must be supported() (tests and benchmarks compare the targets).
    DensitySimdKernel(const DensityKernel& reference, SimdTarget target);

    static bool supported(SimdTarget target);
    static SimdTarget best();
    static const char* name(SimdTarget target);
    SimdTarget target() const { return target_; }

    // out[i] = density(start + (i * dx, 0, 0)) for i in [0, count), x computed as GridGeometry::position
    // does: start.x + dx * float(i).
    void row(glm::vec3 start, float dx, int count, float* out) const;
    // out[i] = density(points[i]); out.size() must be points.size().
    void points(std::span<const glm::vec3> points, std::span<float> out) const;

private:
    DensityUniforms uniforms_;
    std::shared_ptr<const NoiseVolumes> noise_;
    std::shared_ptr<const std::vector<float>> noiseRows_; // simd::DensityInputs::noiseRows; AVX2 only
    const simd::DensityEntryPoints* entry_;
    SimdTarget target_;
};

} // namespace strata
