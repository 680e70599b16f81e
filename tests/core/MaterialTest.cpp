// The material view's model: shapes with their tangent frames, the CPU parallax reference, presets and
// the panes in the project file.

#include "MaterialLayout.h"
#include "MaterialPresets.h"
#include "ParallaxReference.h"
#include "ProjectFile.h"
#include "ShapeMesh.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include <glm/geometric.hpp>

#include <cmath>

#include <gtest/gtest.h>

namespace strata {
namespace {

constexpr MaterialShape kShapes[] = {MaterialShape::Plane, MaterialShape::Cube, MaterialShape::Sphere,
                                     MaterialShape::Cylinder};

TEST(ShapeMesh, EveryShapeHasAnOrthonormalTangentFrameThatFollowsItsUvs)
{
    for (MaterialShape shape : kShapes) {
        SCOPED_TRACE(int(shape));
        const ShapeMesh m = makeShape(shape, 1.0f);
        ASSERT_GT(m.indices.size(), 0u);
        for (const ShapeVertex& v : m.vertices) {
            EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
            EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-4f);
            EXPECT_NEAR(glm::dot(v.normal, glm::vec3(v.tangent)), 0.0f, 1e-4f);
            EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
        }
        // Per triangle, dP/du and dP/dv from the uvs: the vertex tangent must point along dP/du and the
        // bitangent sign * cross(n, t) along dP/dv, or parallax would shift the wrong way.
        int checked = 0;
        for (size_t i = 0; i < m.indices.size(); i += 3) {
            const ShapeVertex &a = m.vertices[m.indices[i]], &b = m.vertices[m.indices[i + 1]],
                              &c = m.vertices[m.indices[i + 2]];
            const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
            const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
            const float det = d1.x * d2.y - d2.x * d1.y;
            if (std::abs(det) < 1e-9f) continue;
            const glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det, dPdv = (e2 * d1.x - e1 * d2.x) / det;
            const glm::vec3 t(a.tangent), bit = glm::cross(a.normal, t) * a.tangent.w;
            EXPECT_GT(glm::dot(glm::normalize(dPdu), t), 0.9f) << "triangle " << i / 3;
            EXPECT_GT(glm::dot(glm::normalize(dPdv), bit), 0.9f) << "triangle " << i / 3;
            // Counter-clockwise seen from outside: the face normal agrees with the vertex normal.
            EXPECT_GT(glm::dot(glm::cross(e1, e2), a.normal + b.normal + c.normal), 0.0f)
                << "triangle " << i / 3;
            ++checked;
        }
        EXPECT_GT(checked, int(m.indices.size() / 3) * 9 / 10);
    }
}

TEST(ShapeMesh, TilingScalesTheTextureAndClosedShapesRepeatWholeTimesAround)
{
    const ShapeMesh once = makeShape(MaterialShape::Plane, 1.0f),
                    twice = makeShape(MaterialShape::Plane, 2.0f);
    EXPECT_EQ(once.uvMax, glm::vec2(1.0f));
    EXPECT_EQ(twice.uvMax, glm::vec2(2.0f));
    for (MaterialShape shape : {MaterialShape::Sphere, MaterialShape::Cylinder}) {
        float maxU = 0;
        for (const ShapeVertex& v : makeShape(shape, 1.3f).vertices)
            if (v.normal.y == 0.0f || shape == MaterialShape::Sphere) maxU = std::max(maxU, v.uv.x);
        EXPECT_FLOAT_EQ(maxU, std::round(maxU)) << "a seam where the texture does not meet itself";
    }
}

HeightImage bumps(int size)
{
    HeightImage h;
    h.width = h.height = size;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const float x = (float(i) + 0.5f) / float(size), y = (float(j) + 0.5f) / float(size);
            h.texels.push_back(0.5f + 0.5f * std::sin(x * 12.566f) * std::cos(y * 6.283f));
        }
    return h;
}

TEST(ParallaxReference, SamplesLikeGlLinearRepeat)
{
    HeightImage h;
    h.width = 2;
    h.height = 1;
    h.texels = {0.0f, 1.0f};
    EXPECT_FLOAT_EQ(h.sample({0.25f, 0.5f}), 0.0f); // a texel centre
    EXPECT_FLOAT_EQ(h.sample({0.5f, 0.5f}), 0.5f);  // half way between the centres
    EXPECT_FLOAT_EQ(h.sample({0.0f, 0.5f}), 0.5f);  // wraps: half way between texel 1 and texel 0
    EXPECT_FLOAT_EQ(h.sample({1.25f, 0.5f}), 0.0f);
}

TEST(ParallaxReference, AFlatTopOrAZeroHeightFactorShiftsNothing)
{
    HeightImage top;
    top.width = top.height = 1;
    top.texels = {1.0f};
    const glm::vec3 view = glm::normalize(glm::vec3(0.5f, 0.2f, 0.6f));
    for (auto t : {ParallaxTechnique::ParallaxOffset, ParallaxTechnique::ParallaxOffsetLimited,
                   ParallaxTechnique::SteepParallax, ParallaxTechnique::Occlusion}) {
        const ParallaxResult r = parallaxUv(top, {0.3f, 0.4f}, view, {t, 0.1f, 8, 32});
        EXPECT_NEAR(r.uv.x, 0.3f, 1e-6f);
        EXPECT_NEAR(r.uv.y, 0.4f, 1e-6f);
        EXPECT_FLOAT_EQ(r.depth, 0.0f);
        EXPECT_EQ(parallaxUv(bumps(32), {0.3f, 0.4f}, view, {t, 0.0f, 8, 32}).uv, glm::vec2(0.3f, 0.4f));
    }
    EXPECT_EQ(parallaxUv(bumps(32), {0.3f, 0.4f}, view, {ParallaxTechnique::NormalMapping, 0.1f, 8, 32}).uv,
              glm::vec2(0.3f, 0.4f));
}

TEST(ParallaxReference, OffsetMappingShiftsAwayFromTheEyeByDepthTimesHeightOverViewZ)
{
    HeightImage h;
    h.width = h.height = 1;
    h.texels = {0.25f}; // depth 0.75 everywhere
    const glm::vec3 view = glm::normalize(glm::vec3(0.6f, 0.0f, 0.8f));
    const ParallaxResult plain =
        parallaxUv(h, {0.5f, 0.5f}, view, {ParallaxTechnique::ParallaxOffset, 0.1f, 8, 32});
    EXPECT_NEAR(plain.uv.x, 0.5f - view.x / view.z * 0.75f * 0.1f, 1e-6f);
    EXPECT_NEAR(plain.uv.y, 0.5f, 1e-6f);
    const ParallaxResult limited =
        parallaxUv(h, {0.5f, 0.5f}, view, {ParallaxTechnique::ParallaxOffsetLimited, 0.1f, 8, 32});
    EXPECT_NEAR(limited.uv.x, 0.5f - view.x * 0.75f * 0.1f, 1e-6f);
}

TEST(ParallaxReference, OcclusionFindsTheTrueIntersectionWithAPlaneOfRelief)
{
    // A constant depth d: the ray from the surface meets it at uv - view.xy / view.z * d * heightFactor.
    // Steep parallax stops on the first layer below (up to one layer too deep); occlusion interpolates
    // between the last two layers and lands on the exact point.
    HeightImage h;
    h.width = h.height = 1;
    h.texels = {0.37f};
    const float depth = 0.63f, factor = 0.08f;
    const glm::vec3 view = glm::normalize(glm::vec3(-0.3f, 0.5f, 0.5f));
    const glm::vec2 exact = glm::vec2(0.5f) - glm::vec2(view.x, view.y) / view.z * depth * factor;
    const ParallaxResult pom =
        parallaxUv(h, {0.5f, 0.5f}, view, {ParallaxTechnique::Occlusion, factor, 8, 32});
    EXPECT_NEAR(pom.uv.x, exact.x, 1e-5f);
    EXPECT_NEAR(pom.uv.y, exact.y, 1e-5f);
    EXPECT_NEAR(pom.depth, depth, 1e-5f);
    const ParallaxResult steep =
        parallaxUv(h, {0.5f, 0.5f}, view, {ParallaxTechnique::SteepParallax, factor, 8, 32});
    const int layers = parallaxLayerCount(view, 8, 32);
    EXPECT_GE(steep.depth, depth);
    EXPECT_LE(steep.depth, depth + 1.0f / float(layers) + 1e-6f);
}

TEST(ParallaxReference, LayerCountGoesFromMaxAtGrazingAnglesToMinHeadOn)
{
    EXPECT_EQ(parallaxLayerCount({0, 0, 1}, 8, 32), 8);
    EXPECT_EQ(parallaxLayerCount({1, 0, 0}, 8, 32), 32);
    EXPECT_EQ(parallaxLayerCount(glm::normalize(glm::vec3(1, 0, 1)), 8, 32), 15); // 32 - 24 * 0.707
}

TEST(ParallaxReference, SelfShadowDarkensOnlyWhatReliefHidesFromTheLight)
{
    // A wall of full height at u in [0.6, 0.7]; the floor elsewhere is at depth 1.
    HeightImage h;
    h.width = 100;
    h.height = 1;
    for (int i = 0; i < 100; ++i) h.texels.push_back(i >= 60 && i < 70 ? 1.0f : 0.0f);
    const ParallaxInputs in{ParallaxTechnique::OcclusionShadowed, 0.1f, 16, 64};
    const glm::vec3 towardsWall = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));
    EXPECT_LT(parallaxShadow(h, {0.55f, 0.5f}, towardsWall, 1.0f, in), 0.5f);       // the wall in the way
    EXPECT_FLOAT_EQ(parallaxShadow(h, {0.25f, 0.5f}, towardsWall, 1.0f, in), 1.0f); // open floor
    EXPECT_FLOAT_EQ(parallaxShadow(h, {0.55f, 0.5f}, -towardsWall * glm::vec3(1, 1, -1), 1.0f, in), 1.0f);
    EXPECT_FLOAT_EQ(parallaxShadow(h, {0.55f, 0.5f}, {0.0f, 0.0f, -1.0f}, 1.0f, in), 0.0f); // sun below
}

TEST(MaterialPresets, TheSeedsFiguresAreOneClickLayouts)
{
    const MaterialViewSettings start = Project::defaults().materials;
    const auto fig7 = applyMaterialPreset("figure7", start);
    ASSERT_TRUE(fig7);
    ASSERT_EQ(fig7->panes.size(), 2u);
    EXPECT_EQ(fig7->panes[0].technique, ParallaxTechnique::NormalMapping);
    EXPECT_EQ(fig7->panes[1].technique, ParallaxTechnique::ParallaxOffset);
    const auto fig8 = applyMaterialPreset("figure8", start);
    ASSERT_TRUE(fig8);
    ASSERT_EQ(fig8->panes.size(), 2u);
    EXPECT_EQ(fig8->panes[0].technique, fig8->panes[1].technique);
    EXPECT_LT(fig8->panes[0].heightFactor * 10, fig8->panes[1].heightFactor);
    const auto wipe = applyMaterialPreset("wipe", start);
    ASSERT_TRUE(wipe);
    EXPECT_TRUE(wipe->wipe);
    EXPECT_EQ(wipe->camera.target, start.camera.target);
    EXPECT_FALSE(applyMaterialPreset("figure9", start));
    for (const QString& name : materialPresetNames()) {
        const auto m = applyMaterialPreset(name, start);
        ASSERT_TRUE(m) << name.toStdString();
        Project p = Project::defaults();
        p.materials = *m;
        EXPECT_TRUE(validateProject(p).empty()) << name.toStdString();
    }
}

TEST(MaterialPresets, LabelsSayTheSettingsThatMatterForTheTechnique)
{
    MaterialPane p = defaultMaterialPane();
    p.technique = ParallaxTechnique::NormalMapping;
    EXPECT_EQ(materialPaneLabel(p), "normal map, brick");
    p.technique = ParallaxTechnique::ParallaxOffset;
    p.heightFactor = 0.25f;
    EXPECT_EQ(materialPaneLabel(p), "offset, h 0.25, brick");
    p.technique = ParallaxTechnique::OcclusionShadowed;
    EXPECT_EQ(materialPaneLabel(p), "POM + shadow, h 0.25, 8-32 layers, brick");
}

TEST(MaterialLayout, PanesSplitTheViewAndTheWipeOverlaysTwo)
{
    const auto three = materialPaneRects(3, 1200, 600, false);
    ASSERT_EQ(three.size(), 3u);
    EXPECT_EQ(three[0], glm::ivec4(0, 0, 400, 600));
    EXPECT_EQ(three[2], glm::ivec4(800, 0, 400, 600));
    // Four on a view less than 2.5:1 wide: two by two, first row on top (y up).
    const auto four = materialPaneRects(4, 1280, 720, false);
    ASSERT_EQ(four.size(), 4u);
    EXPECT_EQ(four[0], glm::ivec4(0, 360, 640, 360));
    EXPECT_EQ(four[3], glm::ivec4(640, 0, 640, 360));
    const auto wide = materialPaneRects(4, 2000, 400, false);
    EXPECT_EQ(wide[1], glm::ivec4(500, 0, 500, 400));
    // Odd sizes: the panes still cover every pixel exactly once.
    const auto odd = materialPaneRects(3, 1001, 7, false);
    EXPECT_EQ(odd[0].z + odd[1].z + odd[2].z, 1001);
    const auto wipe = materialPaneRects(2, 800, 600, true);
    ASSERT_EQ(wipe.size(), 2u);
    EXPECT_EQ(wipe[0], glm::ivec4(0, 0, 800, 600));
    EXPECT_EQ(wipe[1], wipe[0]);
}

QString errorsOf(const ProjectLoad& r)
{
    QStringList lines;
    for (const auto& e : r.errors) lines << e.toString();
    return lines.join(QLatin1Char('\n'));
}

ProjectLoad loadWithMaterials(const QJsonObject& materials)
{
    QJsonObject root{{"format", "strata-project"},
                     {"version", 1},
                     {"density", QJsonObject{{"preset", "sphere"}}},
                     {"materials", materials}};
    return parseProject(QJsonDocument(root).toJson(), QStringLiteral("/projects"));
}

TEST(MaterialProjectFile, PanesCameraAndWipeRoundTrip)
{
    QTemporaryDir dir;
    Project p = Project::defaults();
    p.materials = *applyMaterialPreset("wipe", p.materials);
    p.materials.wipePosition = 0.3f;
    p.materials.camera.yaw = -70.0f;
    p.materials.panes[1].shape = MaterialShape::Cylinder;
    p.materials.panes[1].tiling = 2.5f;
    p.materials.panes[1].minLayers = 4;
    const QString path = dir.filePath("m.strata.json");
    ASSERT_EQ(saveProject(p, path), std::nullopt);
    const ProjectLoad r = loadProject(path);
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    EXPECT_EQ(r.project->materials, p.materials);
}

TEST(MaterialProjectFile, BadPanesAreReportedByJsonPath)
{
    auto paneWith = [](const char* key, const QJsonValue& v) {
        QJsonObject pane{{"shape", "sphere"}};
        pane.insert(QLatin1String(key), v);
        return QJsonObject{{"panes", QJsonArray{pane}}};
    };
    EXPECT_TRUE(errorsOf(loadWithMaterials(paneWith("shape", "torus")))
                    .contains("materials.panes[0].shape: expected one of plane, cube, sphere, cylinder"));
    EXPECT_TRUE(errorsOf(loadWithMaterials(paneWith("technique", "relief")))
                    .contains("materials.panes[0].technique: expected one of colour, normal"));
    EXPECT_TRUE(
        errorsOf(loadWithMaterials(paneWith("heightFactor", 3))).contains("materials.panes[0].heightFactor"));
    EXPECT_TRUE(errorsOf(loadWithMaterials(paneWith("minLayers", 100)))
                    .contains("materials.panes[0].minLayers: must not exceed maxLayers (100 > 32)"));
    EXPECT_TRUE(errorsOf(loadWithMaterials({{"panes", QJsonArray{}}}))
                    .contains("materials.panes: needs at least one pane"));
    QJsonArray five;
    for (int i = 0; i < 5; ++i) five.append(QJsonObject{});
    EXPECT_TRUE(
        errorsOf(loadWithMaterials({{"panes", five}})).contains("materials.panes: at most 4 entries"));
    EXPECT_TRUE(errorsOf(loadWithMaterials({{"wipe", true}, {"panes", QJsonArray{QJsonObject{}}}}))
                    .contains("materials.wipe: an A/B wipe needs two panes, the project has 1"));
    EXPECT_TRUE(errorsOf(loadWithMaterials({{"wipePosition", 1.5}})).contains("materials.wipePosition"));
    EXPECT_TRUE(errorsOf(loadWithMaterials({{"camera", QJsonObject{{"pitch", 95}}}}))
                    .contains("materials.camera.pitch"));
}

TEST(MaterialProjectFile, APaneNamingNoTextureSetIsAWarningNotARefusal)
{
    QJsonObject root{
        {"format", "strata-project"},
        {"version", 1},
        {"density", QJsonObject{{"preset", "sphere"}}},
        {"textureSets", QJsonArray{QJsonObject{{"name", "rock"}}}},
        {"triplanar", QJsonObject{{"x", "rock"}, {"yTop", "rock"}, {"yBottom", "rock"}, {"z", "rock"}}},
        {"materials", QJsonObject{{"panes", QJsonArray{QJsonObject{{"textureSet", "marble"}}}}}}};
    const ProjectLoad r = parseProject(QJsonDocument(root).toJson(), "/p");
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].path, "materials.panes[0].textureSet");
    EXPECT_TRUE(r.warnings[0].message.contains("no texture set named \"marble\" (the project's sets: rock)"));
}

TEST(MaterialProjectFile, OldFilesWithoutAMaterialSectionGetTheDefaultPanes)
{
    const ProjectLoad r = loadWithMaterials({});
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    EXPECT_EQ(r.project->materials, Project::defaults().materials);
    EXPECT_EQ(r.project->materials.panes.size(), 4u);
}

TEST(MaterialProjectFile, OverridesReachPaneFields)
{
    QJsonObject root{
        {"format", "strata-project"}, {"version", 1}, {"density", QJsonObject{{"preset", "sphere"}}}};
    ASSERT_EQ(applyOverride(root, "materials.panes[2].shape=cube"), std::nullopt);
    ASSERT_EQ(applyOverride(root, "materials.wipe=false"), std::nullopt);
    const ProjectLoad r = readProject(root, "/p");
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    EXPECT_EQ(r.project->materials.panes[2].shape, MaterialShape::Cube);
    EXPECT_TRUE(applyOverride(root, "materials.panes[0].colour=red")->contains("has no field 'colour'"));
}

} // namespace
} // namespace strata
