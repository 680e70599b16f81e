// Golden renders of the bundled projects, headless. Goldens are regenerated only on purpose, with the
// reason in the commit message.

#include "ColourConfig.h"
#include "GoldenImage.h"
#include "HeadlessGlContext.h"
#include "OffscreenRender.h"
#include "ProjectFile.h"
#include "TerrainBuilder.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace strata {
namespace {

// llvmpipe renders these bit-identically run after run; the slack absorbs another Mesa version's
// rasterisation and rounding differences along silhouettes: 3/255 per channel, 0.5 % of samples.
constexpr test::GoldenTolerance kTolerance{3.0 / 255.0, 0.005};

std::string renderBundled(const char* project, const QStringList& overrides, int w, int h,
                          std::string name = {})
{
    unsetenv("DISPLAY");
    render::HeadlessGlContext gl;
    if (!gl.create()) return gl.error();
    const ProjectLoad r = loadProject(
        QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/%1.strata.json").arg(QLatin1String(project)),
        overrides);
    if (!r.ok()) return "project did not load";
    Mesh mesh;
    TerrainBuilder().build(*r.project, mesh);
    render::RenderedImage image;
    // Through the bundled OCIO config, as `strata render` does.
    std::string warning;
    if (std::string e = render::renderImage(*r.project, mesh, w, h, image, 4096,
                                            render::ColourConfig::bundled(), &warning);
        !e.empty())
        return e;
    if (!warning.empty()) return warning;
    if (name.empty()) {
        name = project;
        for (const QString& o : overrides) name += "-" + o.section(QLatin1Char('='), 1).toStdString();
    }
    return test::compareWithGolden(image, name, kTolerance);
}

TEST(GoldenRender, SphereShaded)
{
    EXPECT_EQ(renderBundled("sphere", {}, 192, 144), "");
}
TEST(GoldenRender, TorusShaded)
{
    EXPECT_EQ(renderBundled("torus", {}, 192, 144), "");
}
TEST(GoldenRender, CascadesShaded)
{
    EXPECT_EQ(renderBundled("cascades", {}, 160, 180), "");
}
TEST(GoldenRender, CascadesNormals)
{
    EXPECT_EQ(renderBundled("cascades", {"view.debug=normals"}, 160, 180), "");
}
TEST(GoldenRender, CascadesAmbientOcclusion)
{
    EXPECT_EQ(renderBundled("cascades", {"view.debug=ao"}, 160, 180), "");
}

// The comparison is not vacuous: a smaller sphere against the sphere's golden fails, and the output is
// saved beside the golden for a look.
TEST(GoldenRender, ADifferentImageFailsAndIsSavedBesideTheGolden)
{
    const std::string result = renderBundled("sphere", {"density.radius=0.6"}, 192, 144, "sphere");
    EXPECT_NE(result.find("samples differ by more than"), std::string::npos) << result;
    const std::string saved = STRATA_SOURCE_DIR "/tests/goldens/sphere.actual.png";
    EXPECT_TRUE(std::filesystem::exists(saved));
    std::filesystem::remove(saved);
}

} // namespace
} // namespace strata
