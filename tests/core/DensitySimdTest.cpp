// The SIMD density (shaders/density.glsl compiled against the 8-lane prelude) against the scalar kernel,
// the reference, on random points and grid rows of every preset, on every SIMD target this CPU runs.
//
// Tolerance: |simd - scalar| <= kRelative * (1 + |scalar|) + the scalar kernel's own change when the
// point moves by kUlps units in the last place along any axis. The two compile one source and read the
// same texels; they differ only in rounding, and the density amplifies rounding by its steepness:
// - sin and cos are Cody-Waite reduction plus Cephes-style polynomials (SimdMath.h), within a few ulp
//   of libm's; pow(r, e) is 2^(e log2 r) by series, within about 1e-6 relative for r^16 where std::pow
//   is correctly rounded. These give the kRelative term.
// - the AVX2 build contracts a * b + c into FMAs (one rounding instead of two): a grid row's x, the noise
//   blends, every sum. A warp whose blend rounds differently moves the point where the pillars, the
//   channel and the later octaves are read by about an ulp of the position; near the channel's or a
//   pillar's axis (1 / |h|) or under a high-frequency octave that moves the value by far more than its
//   relative rounding, so the second term asks the reference how much an ulp-sized move changes it.
// Measured (GCC 12, glibc 2.36): beyond the second term, at most 6e-7 of (1 + |value|) on these points
// (the pow cases; 2e-7 elsewhere), recorded per case as a test property; 1e-5 and 2 ulps leave room for other
// compilers and libms while still catching a wrong texel, channel, octave or branch (each of those is off by
// 1e-2 of the value or more).

#include "DensityEvaluation.h"
#include "DensitySimdKernel.h"
#include "Project.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace strata {
namespace {

constexpr float kRelative = 1e-5f;
constexpr float kUlps = 2.0f;

struct Case {
    std::string name;
    DensitySettings density;
};

// Every preset with the default project's warp and density octaves and its four pillars; the hard floor
// on; the cascades preset also with a non-default edge exponent (the pow path) and a strong helix.
std::vector<Case> cases()
{
    const DensitySettings base = Project::defaults().density;
    std::vector<Case> out;
    auto add = [&](std::string name, DensityPreset preset, auto edit) {
        DensitySettings d = base;
        d.preset = preset;
        d.floorEnabled = true;
        d.floorHeight = -2.5f;
        d.floorStrength = 4.0f;
        edit(d);
        out.push_back({std::move(name), d});
    };
    add("sphere", DensityPreset::Sphere, [](DensitySettings& d) { d.radius = 0.9f; });
    add("torus", DensityPreset::Torus, [](DensitySettings& d) {
        d.majorRadius = 0.8f;
        d.minorRadius = 0.3f;
    });
    add("cascades", DensityPreset::Cascades, [](DensitySettings&) {});
    add("cascades, no floor", DensityPreset::Cascades, [](DensitySettings& d) { d.floorEnabled = false; });
    add("cascades, edge exponent 2.5 (pow)", DensityPreset::Cascades, [](DensitySettings& d) {
        d.edgeExponent = 2.5f;
        d.helixTwist = 3.7f;
        d.shelfFrequency = 9.0f;
    });
    add("cascades, edge exponent 16 (pow)", DensityPreset::Cascades,
        [](DensitySettings& d) { d.edgeExponent = 16.0f; });
    add("terrain", DensityPreset::Terrain, [](DensitySettings& d) {
        d.groundHeight = 0.3f;
        d.groundStrength = 2.0f;
    });
    add("terrain, high-frequency warp", DensityPreset::Terrain, [](DensitySettings& d) {
        d.octaves.push_back({3, 2.7f, 0.2f, NoiseTarget::Warp, {}});
        d.octaves.push_back({1, 5.3f, 0.5f, NoiseTarget::Density, {}});
    });
    return out;
}

std::vector<SimdTarget> targets()
{
    std::vector<SimdTarget> out{SimdTarget::Baseline};
    if (DensitySimdKernel::supported(SimdTarget::Avx2)) out.push_back(SimdTarget::Avx2);
    return out;
}

// Points a little beyond the default volume (x, z in [-1.5, 1.5], y in [-4, 4]) so the noise wraps.
std::vector<glm::vec3> randomPoints(size_t count, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> h(-1.7f, 1.7f), v(-4.3f, 4.3f);
    std::vector<glm::vec3> out(count);
    for (glm::vec3& p : out) p = {h(rng), v(rng), h(rng)};
    return out;
}

// The reference's largest change when p moves by kUlps ulps (of its largest coordinate) along an axis.
float steepness(const DensityKernel& scalar, glm::vec3 p, float reference)
{
    const float size = std::max({1.0f, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    const float step = kUlps * (std::nextafter(size, 2.0f * size) - size);
    float worst = 0.0f;
    for (int axis = 0; axis < 3; ++axis)
        for (const float sign : {-1.0f, 1.0f}) {
            glm::vec3 q = p;
            q[axis] += sign * step;
            worst = std::max(worst, std::fabs(scalar(q) - reference));
        }
    return worst;
}

float allowed(const DensityKernel& scalar, glm::vec3 p, float reference)
{
    return kRelative * (1.0f + std::fabs(reference)) + steepness(scalar, p, reference);
}

TEST(DensitySimd, MatchesTheScalarKernelOnRandomPoints)
{
    // 4099 points: the last call has three, so a short group (lanes repeating a point) is covered.
    const std::vector<glm::vec3> points = randomPoints(4099, 12);
    for (const Case& c : cases()) {
        const DensityKernel scalar(c.density);
        for (const SimdTarget target : targets()) {
            const DensitySimdKernel simd(scalar, target);
            std::vector<float> out(points.size());
            simd.points(points, out);
            double worst = 0.0; // the largest difference beyond the steepness term, relative
            for (size_t i = 0; i < points.size(); ++i) {
                const float ref = scalar(points[i]);
                ASSERT_NEAR(out[i], ref, allowed(scalar, points[i], ref))
                    << c.name << ", " << DensitySimdKernel::name(target) << ", point " << i;
                const double excess = std::fabs(out[i] - ref) - steepness(scalar, points[i], ref);
                worst = std::max(worst, excess / (1.0 + std::fabs(ref)));
            }
            RecordProperty(c.name + " " + DensitySimdKernel::name(target), std::to_string(worst));
        }
    }
}

TEST(DensitySimd, GridRowsMatchTheScalarKernel)
{
    // Rows take the AVX2 unit's window lookups (neighbouring samples share noise cells) where the random
    // points above take the general path; odd row lengths leave short last groups.
    for (const Case& c : cases()) {
        const DensityKernel scalar(c.density);
        const GridGeometry g = GridGeometry::spanning({37, 29, 5}, {-1.5f, -4.0f, -1.5f}, {1.5f, 4.0f, 1.5f});
        for (const SimdTarget target : targets()) {
            const DensitySimdKernel simd(scalar, target);
            ScalarField field;
            evaluateDensity(simd, g, field, 2);
            for (int k = 0; k < g.points.z; ++k)
                for (int j = 0; j < g.points.y; ++j)
                    for (int i = 0; i < g.points.x; ++i) {
                        const float ref = scalar(g.position(i, j, k));
                        ASSERT_NEAR(field.at(i, j, k), ref, allowed(scalar, g.position(i, j, k), ref))
                            << c.name << ", " << DensitySimdKernel::name(target) << ", sample " << i << " "
                            << j << " " << k;
                    }
        }
    }
}

TEST(DensitySimd, GridEvaluationUsesTheFastestTarget)
{
    const Project project = Project::defaults();
    const DensityKernel scalar(project.density);
    const GridGeometry g = GridGeometry::spanning({19, 33, 7}, {-1.5f, -4.0f, -1.5f}, {1.5f, 4.0f, 1.5f});
    ScalarField simd, best, reference;
    evaluateDensity(scalar, g, simd, 2);
    evaluateDensity(DensitySimdKernel(scalar, DensitySimdKernel::best()), g, best, 2);
    evaluateDensityScalar(scalar, g, reference, 2);
    EXPECT_EQ(simd.values, best.values);
    ASSERT_EQ(simd.values.size(), reference.values.size());
    for (int k = 0; k < g.points.z; ++k)
        for (int j = 0; j < g.points.y; ++j)
            for (int i = 0; i < g.points.x; ++i) {
                const float ref = reference.at(i, j, k);
                ASSERT_NEAR(simd.at(i, j, k), ref, allowed(scalar, g.position(i, j, k), ref))
                    << i << " " << j << " " << k;
            }
}

TEST(DensitySimd, SinCosAndPowAgainstLibm)
{
    // The polynomials alone, through the density: the cascades preset without octaves, pillars, channel
    // or edge is f = dot((cos(v t), r sin(v t)), h) + shelf * cos(v s), with large arguments here.
    DensitySettings d = Project::defaults().density;
    d.octaves.clear();
    d.pillars.clear();
    d.channel = 0.0f;
    d.edge = 0.0f;
    d.helixTwist = 61.0f; // arguments up to 260 radians: the reduction's many-quadrant range
    d.shelfFrequency = 250.0f;
    const DensityKernel scalar(d);
    const std::vector<glm::vec3> points = randomPoints(2048, 5);
    for (const SimdTarget target : targets()) {
        std::vector<float> out(points.size());
        DensitySimdKernel(scalar, target).points(points, out);
        for (size_t i = 0; i < points.size(); ++i) {
            const float ref = scalar(points[i]);
            ASSERT_NEAR(out[i], ref, allowed(scalar, points[i], ref))
                << DensitySimdKernel::name(target) << ", point " << i;
        }
    }
}

} // namespace
} // namespace strata
