// The density function (shaders/density.glsl compiled as C++) against values worked out by hand.

#include "DensityEvaluation.h"
#include "DensityKernel.h"
#include "Project.h"

#include <gtest/gtest.h>

namespace strata {
namespace {

DensitySettings cascadesWithoutNoise()
{
    DensitySettings d = Project::defaults().density;
    d.octaves.clear();
    return d;
}

TEST(Density, CascadesMatchesTheFormulaByHand)
{
    const DensityKernel f(cascadesWithoutNoise());
    // At (x, y, z) = (0.5, 0, 0): h = (0.5, 0), v = 0.
    //   pillars  1/|h-P|-1 for P = (0.4,-0.8), (0.4,1), (-0.8,-0.4), (-0.4,1):
    //            1/sqrt(0.65)-1 + 1/sqrt(1.01)-1 + 1/sqrt(1.85)-1 + 1/sqrt(1.81)-1 = -0.286108
    //   channel  -(1/0.5 - 3) = +1
    //   edge     -2 * 0.5^3 = -0.25
    //   helix    dot((cos 0, 3 sin 0), (0.5, 0)) = 0.5
    //   shelves  5 cos 0 = 5                                   total 5.963892
    EXPECT_NEAR(f({0.5f, 0.0f, 0.0f}), 5.963892f, 1e-4f);
    EXPECT_NEAR(f({0.0f, 1.0f, 0.5f}), 5.402859f, 1e-4f);
    EXPECT_NEAR(f({-1.0f, -2.0f, 0.3f}), -3.057987f, 1e-4f);
    EXPECT_NEAR(f({1.2f, 3.5f, -1.1f}), -12.424422f, 1e-4f);
}

TEST(Density, EpsilonKeepsThePillarAxisFinite)
{
    const DensityKernel f(cascadesWithoutNoise());
    EXPECT_TRUE(std::isfinite(f({0.4f, 0.0f, -0.8f}))) << "on a pillar's axis";
    EXPECT_TRUE(std::isfinite(f({0.0f, 0.0f, 0.0f}))) << "on the channel's axis";
}

TEST(Density, SphereAndTorus)
{
    DensitySettings d = Project::defaults().density;
    d.octaves.clear();
    d.preset = DensityPreset::Sphere;
    d.radius = 0.8f;
    EXPECT_NEAR(DensityKernel(d)({0.1f, 0.2f, 0.3f}), 0.425834f, 1e-5f);
    d.preset = DensityPreset::Torus;
    d.majorRadius = 0.7f;
    d.minorRadius = 0.25f;
    // ring distance: |(0.5, 0.1)| - 0.7 = -0.19010, then 0.25 - |(-0.19010, 0.2)| = -0.025930
    EXPECT_NEAR(DensityKernel(d)({0.5f, 0.2f, 0.1f}), -0.025930f, 1e-5f);
}

TEST(Density, HardFloorAddsBelowItsHeight)
{
    DensitySettings d = Project::defaults().density;
    d.octaves.clear();
    d.preset = DensityPreset::Terrain;
    d.groundHeight = 0.0f;
    d.groundStrength = 1.0f;
    d.floorEnabled = true;
    d.floorHeight = -1.0f;
    d.floorStrength = 10.0f;
    const DensityKernel f(d);
    EXPECT_NEAR(f({0, 0.5f, 0}), -0.5f, 1e-6f) << "above the floor: the ground plane alone";
    EXPECT_NEAR(f({0, -2.0f, 0}), 2.0f + 10.0f, 1e-5f) << "well below: full floor strength";
}

TEST(Density, NoiseOctavesWarpAndAddDetail)
{
    DensitySettings d = cascadesWithoutNoise();
    const DensityKernel plain(d);
    d.octaves.push_back({2, 1.5f, 0.6f, NoiseTarget::Density, {}});
    const DensityKernel detailed(d);
    const NoiseVolumes& noise = detailed.noise();
    const glm::vec3 p(0.3f, 0.7f, -0.2f);
    EXPECT_NEAR(detailed(p), plain(p) + 0.6f * noise.sample(2, p * 1.5f).x, 1e-5f);

    d.octaves = {{1, 0.25f, 0.3f, NoiseTarget::Warp, {}}};
    const DensityKernel warped(d);
    const glm::vec3 q = p + 0.3f * glm::vec3(noise.sample(1, p * 0.25f));
    EXPECT_NEAR(warped(p), plain(q), 1e-5f);
}

TEST(Density, GridEvaluationMatchesPointEvaluation)
{
    const Project project = Project::defaults();
    const DensityKernel f(project.density);
    ScalarField grid;
    const GridGeometry g = GridGeometry::spanning({9, 17, 9}, {-1.5f, -4, -1.5f}, {1.5f, 4, 1.5f});
    // The scalar grid path is the point kernel, sample for sample; the SIMD path (evaluateDensity) agrees
    // with it to a tolerance, tested in DensitySimdTest.cpp.
    evaluateDensityScalar(f, g, grid, 2);
    for (int k = 0; k < 9; k += 4)
        for (int j = 0; j < 17; j += 5)
            for (int i = 0; i < 9; i += 3) EXPECT_EQ(grid.at(i, j, k), f(g.position(i, j, k)));
    // Trilinear sampling reproduces the samples at grid points; beyond the grid it reads the nearest
    // boundary point (clamp to edge), never the density function.
    EXPECT_EQ(sampleField(grid, g.position(3, 5, 4)), grid.at(3, 5, 4));
    EXPECT_EQ(sampleField(grid, {5.0f, g.position(0, 5, 0).y, 1.5f}), grid.at(8, 5, 8));
    EXPECT_EQ(sampleField(grid, {-9.0f, -20.0f, g.position(0, 0, 2).z}), grid.at(0, 0, 2));
    const float between = 0.5f * (grid.at(8, 5, 8) + grid.at(8, 6, 8));
    // An axis of a single point (a coarse copy of a thin volume) is read at that point, inside its buffer.
    ScalarField sheet;
    sheet.resize(GridGeometry{glm::ivec3(3, 1, 2), glm::vec3(0.0f), glm::vec3(1.0f)});
    for (size_t n = 0; n < sheet.values.size(); ++n) sheet.values[n] = float(n);
    EXPECT_EQ(sampleField(sheet, {0.5f, 0.7f, 1.0f}), 0.5f * (sheet.at(0, 0, 1) + sheet.at(1, 0, 1)));
    EXPECT_EQ(sampleField(sheet, {2.0f, -3.0f, 0.0f}), sheet.at(2, 0, 0));
    EXPECT_NEAR(sampleField(grid, {7.0f, 0.5f * (g.position(0, 5, 0).y + g.position(0, 6, 0).y), 9.0f}),
                between, 1e-6f);
}

} // namespace
} // namespace strata
