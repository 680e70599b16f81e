// The terrain's scene and the material view's drawn in steps (beginScene/renderStep, RestFrame: the
// viewport's frame at rest, issue 17) are the scenes drawn whole, and the sun's shadow map is drawn again
// only for a new mesh or another sun, on the CPU mesh's path and the GPU mesher's.

#include "DisplayTarget.h"
#include "GpuTerrainMesher.h"
#include "HeadlessGlSuite.h"
#include "MaterialPresets.h"
#include "MaterialRenderer.h"
#include "ProjectFile.h"
#include "RestFrame.h"
#include "TerrainBuilder.h"
#include "TerrainRenderer.h"
#include "TextureCache.h"
#include "TriplanarImages.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

namespace strata::render {
namespace {

using SteppedSceneTest = HeadlessGlSuite;

constexpr int kWidth = 200, kHeight = 150;

Project sphere()
{
    const ProjectLoad r = loadProject(QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/sphere.strata.json"));
    EXPECT_TRUE(r.ok());
    Project p = *r.project;
    p.light.shadows = true; // the map is drawn
    return p;
}

template <class Renderer>
std::vector<uint16_t> scenePixels(Renderer& renderer, int width = kWidth, int height = kHeight)
{
    std::vector<uint16_t> pixels(size_t(width) * size_t(height) * 4);
    renderer.readScene(pixels.data());
    return pixels;
}

std::vector<uint8_t> displayPixels(const DisplayTarget& target, int width = kWidth, int height = kHeight)
{
    std::vector<uint8_t> pixels(size_t(width) * size_t(height) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
}

TEST_F(SteppedSceneTest, TheSceneInStepsIsTheSceneDrawnWhole)
{
    const Project p = sphere();
    Mesh mesh;
    TerrainBuilder().build(p, mesh);
    ASSERT_GT(mesh.triangleCount(), 3000u);
    TerrainRenderer renderer;
    ASSERT_TRUE(renderer.initialize());
    renderer.upload(mesh);
    const PreviewFrame f = terrainFrame(p, kWidth, kHeight);

    renderer.renderScene(f);
    const std::vector<uint16_t> whole = scenePixels(renderer);
    // A thousand triangles a step: the shadow map's pass and the scene's each in several steps. The map is
    // drawn again for the comparison (another mesh number, the same mesh).
    renderer.upload(mesh);
    renderer.beginScene(f, 1000);
    int steps = 0;
    while (renderer.renderStep()) ++steps;
    const size_t perPass = (mesh.triangleCount() + 999) / 1000;
    EXPECT_GE(size_t(steps), 2 * perPass + 1); // the map's steps, the scene's, the resolve
    EXPECT_EQ(renderer.shadowMapDraws(), 2u);
    EXPECT_TRUE(scenePixels(renderer) == whole) << "the scene drawn in steps differs from the scene drawn whole";
    // Again with no change: the map is kept.
    renderer.beginScene(f, 1000);
    int again = 0;
    while (renderer.renderStep()) ++again;
    EXPECT_EQ(renderer.shadowMapDraws(), 2u);
    EXPECT_LT(again, steps);
    renderer.release();
}

TEST_F(SteppedSceneTest, TheFrameAtRestIsPresentedWholeAndEqualsTheFrameDrawnWhole)
{
    const Project p = sphere();
    Mesh mesh;
    TerrainBuilder().build(p, mesh);
    TerrainRenderer renderer;
    ASSERT_TRUE(renderer.initialize());
    renderer.upload(mesh);
    const PreviewFrame f = terrainFrame(p, kWidth, kHeight);
    const DisplayTarget reference(kWidth, kHeight, GL_RGBA8), shown(kWidth, kHeight, GL_RGBA8);
    renderer.renderScene(f);
    renderer.present(reference.framebuffer, p.colour);
    const std::vector<uint8_t> whole = displayPixels(reference);

    RestFrame rest;
    rest.start(renderer, f, p.colour);
    // Polled as the viewport's timer does (a minute at most: a frame of this size takes well under one).
    for (int polls = 0; !rest.advance(); ++polls) {
        ASSERT_TRUE(rest.inProgress());
        ASSERT_LT(polls, 60000);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_TRUE(rest.complete());
    EXPECT_GE(rest.steps(), 3); // the scene (one step: the sphere is small), the resolve, the view transform
    EXPECT_GT(rest.costMs(), 0.0);
    rest.presentTo(shown.framebuffer);
    EXPECT_TRUE(displayPixels(shown) == whole) << "the frame at rest differs from the frame drawn whole";

    // Dropped part-way, it is not complete and presents nothing; started again it completes.
    rest.start(renderer, f, p.colour);
    rest.advance();
    rest.cancel();
    EXPECT_FALSE(rest.inProgress());
    EXPECT_FALSE(rest.advance());
    rest.start(renderer, f, p.colour);
    for (int polls = 0; !rest.advance() && polls < 60000; ++polls) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_TRUE(rest.complete());
    rest.release();
    renderer.release();
}

// Issue 17 (review): on the GPU mesher's path the map was drawn again for every frame.
TEST_F(SteppedSceneTest, TheShadowMapIsDrawnAgainOnlyForANewMeshOrAnotherSun)
{
    const Project p = sphere();
    PreviewFrame f = terrainFrame(p, kWidth, kHeight);
    TerrainRenderer renderer;
    ASSERT_TRUE(renderer.initialize());

    // The CPU mesh.
    Mesh mesh;
    TerrainBuilder().build(p, mesh);
    renderer.upload(mesh);
    renderer.renderScene(f);
    renderer.renderScene(f);
    EXPECT_EQ(renderer.shadowMapDraws(), 1u) << "two frames with no change drew the map twice";

    // The GPU mesher's mesh.
    GpuTerrainMesher gpu;
    ASSERT_TRUE(bool(gpu.initialize()));
    const auto requested = gpu.request(p);
    ASSERT_TRUE(bool(requested));
    ASSERT_GT(*requested, 0);
    gpu.finish();
    renderer.setGpuMesher(&gpu);
    renderer.renderScene(f);
    EXPECT_EQ(renderer.shadowMapDraws(), 2u); // another mesh
    renderer.renderScene(f);
    renderer.renderScene(f);
    EXPECT_EQ(renderer.shadowMapDraws(), 2u) << "frames with no change drew the GPU mesh's map again";
    renderer.setGpuMesher(&gpu); // the mesher swapped in another mesh: the viewport says so this way
    renderer.renderScene(f);
    EXPECT_EQ(renderer.shadowMapDraws(), 3u);
    f.light.azimuth += 10.0f; // another sun
    renderer.renderScene(f);
    EXPECT_EQ(renderer.shadowMapDraws(), 4u);
    // A frame without shadows (the budget's reduced frames) leaves the map as it is.
    PreviewFrame fast = f;
    fast.quality.shadows = false;
    renderer.renderScene(fast);
    renderer.renderScene(f);
    EXPECT_EQ(renderer.shadowMapDraws(), 4u);

    renderer.setGpuMesher(nullptr);
    renderer.release();
    gpu.release();
}

// The material view in steps (bands of each pane's rows, the resolve in bands, the overlay) is the view
// drawn whole, pixel for pixel, in every layout (the techniques' four panes, the shapes' with culling and
// depth cleared a pane at a time, the wipe's two sides of the line, none at all), with every antialiasing,
// for a tile of a larger image as exports draw it, and with the GL state disturbed between steps as the
// viewport's event loop may; and presented through RestFrame.
TEST_F(SteppedSceneTest, TheMaterialViewInStepsIsTheViewDrawnWhole)
{
    constexpr int kW = 400, kH = 300; // four panes of 200x150: bands that start off the 64-row tiles
    const ProjectLoad r = loadProject(QStringLiteral(":/projects/cascades.strata.json"));
    ASSERT_TRUE(r.ok());
    Project p = *r.project;
    MaterialRenderer renderer;
    ASSERT_TRUE(renderer.initialize());
    TextureCache cache(ColourConfig::bundled());
    for (const char* layout : {"techniques", "shapes", "wipe", ""}) {
        SCOPED_TRACE(layout);
        if (*layout) {
            const std::optional<MaterialViewSettings> view = applyMaterialPreset(QString::fromLatin1(layout), p.materials);
            ASSERT_TRUE(view);
            p.materials = *view;
        } else {
            p.materials.panes.clear();
        }
        QStringList warnings;
        renderer.setPaneImages(loadMaterialImages(p, cache, warnings));
        EXPECT_TRUE(warnings.isEmpty()) << warnings.join(QLatin1Char('\n')).toStdString();
        for (const Antialiasing aa : {Antialiasing::EdgeFilter, Antialiasing::None, Antialiasing::Multisample}) {
            SCOPED_TRACE(int(aa));
            MaterialFrame f = materialFrame(p, kW, kH);
            f.quality.antialiasing = aa;
            renderer.renderScene(f);
            const std::vector<uint16_t> whole = scenePixels(renderer, kW, kH);
            // 1,000 pixels a step: many bands of a few rows. 14,000: bands of 64 rows or more, their edges
            // moved onto the rasteriser's 64-row tiles (multisampled, a pane is one step).
            for (const size_t pixels : {size_t(1000), size_t(14000)}) {
                renderer.beginScene(f, pixels);
                int steps = 0;
                while (renderer.renderStep()) {
                    ++steps;
                    // What the event loop may leave between steps: another framebuffer, blending, a scissor.
                    glBindFramebuffer(GL_FRAMEBUFFER, 0);
                    glEnable(GL_BLEND);
                    glEnable(GL_SCISSOR_TEST);
                    glScissor(0, 0, 1, 1);
                    glDepthMask(GL_FALSE);
                }
                glDisable(GL_BLEND);
                glDisable(GL_SCISSOR_TEST);
                glDepthMask(GL_TRUE);
                if (aa != Antialiasing::Multisample && *layout)
                    EXPECT_GE(steps, int(kW * kH / pixels)); // every pixel in a band of at most `pixels`
                EXPECT_TRUE(scenePixels(renderer, kW, kH) == whole)
                    << "the view drawn in steps of " << pixels << " pixels differs from the view drawn whole";
            }
        }
        // A tile of a larger image, as a large export draws it: the same in steps.
        MaterialFrame tiled = materialFrame(p, 2 * kW, 2 * kH);
        tiled.tile = glm::ivec4(kW / 2, kH / 3, kW, kH);
        renderer.renderScene(tiled);
        const std::vector<uint16_t> tileWhole = scenePixels(renderer, kW, kH);
        renderer.beginScene(tiled, 5000);
        while (renderer.renderStep()) {
        }
        EXPECT_TRUE(scenePixels(renderer, kW, kH) == tileWhole) << "a tile drawn in steps differs";

        // Through RestFrame, as the viewport draws it at rest: what it presents is the view drawn whole.
        const MaterialFrame f = materialFrame(p, kW, kH);
        const DisplayTarget reference(kW, kH, GL_RGBA8), shown(kW, kH, GL_RGBA8);
        renderer.renderScene(f);
        renderer.present(reference.framebuffer, p.colour);
        RestFrame rest;
        rest.start(renderer, f, p.colour);
        for (int polls = 0; !rest.advance(); ++polls) {
            ASSERT_LT(polls, 60000);
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        EXPECT_GE(rest.steps(), 10); // the panes, four bands of the resolve, the overlay, four of the transform
        rest.presentTo(shown.framebuffer);
        EXPECT_TRUE(displayPixels(shown, kW, kH) == displayPixels(reference, kW, kH)) << "RestFrame's view differs";
        rest.release();
    }
    renderer.release();
}

} // namespace
} // namespace strata::render
