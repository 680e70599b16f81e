#include "MaterialPresets.h"

#include "ParamTable.h"

#include <algorithm>
#include <array>
#include <span>

namespace strata {
namespace {

constexpr MaterialPreset kPresets[] = {
    {"techniques", "four techniques on the brick plane: normal mapping, parallax offset, steep parallax, "
                   "occlusion with self-shadowing"},
    {"figure7", "the seed's figure 7: normal mapping (a) against parallax offset mapping (b)"},
    {"figure8", "the seed's figure 8: parallax offset with a height factor too low (a) and too high (b)"},
    {"shapes", "parallax occlusion with self-shadowing on the plane, cube, sphere and cylinder"},
    {"wipe", "A/B wipe: normal mapping against occlusion with self-shadowing, split by a draggable line"},
};

MaterialPane pane(MaterialShape shape, ParallaxTechnique technique, float heightFactor)
{
    MaterialPane p = defaultMaterialPane();
    p.shape = shape;
    p.technique = technique;
    p.heightFactor = heightFactor;
    return p;
}

QString techniqueWords(ParallaxTechnique t)
{
    switch (t) {
    case ParallaxTechnique::ColourOnly:
        return QStringLiteral("colour only");
    case ParallaxTechnique::NormalMapping:
        return QStringLiteral("normal map");
    case ParallaxTechnique::ParallaxOffset:
        return QStringLiteral("offset");
    case ParallaxTechnique::ParallaxOffsetLimited:
        return QStringLiteral("offset limited");
    case ParallaxTechnique::SteepParallax:
        return QStringLiteral("steep");
    case ParallaxTechnique::Occlusion:
        return QStringLiteral("POM");
    case ParallaxTechnique::OcclusionShadowed:
        return QStringLiteral("POM + shadow");
    }
    return {};
}

bool usesHeight(ParallaxTechnique t)
{
    return t >= ParallaxTechnique::ParallaxOffset;
}

bool usesLayers(ParallaxTechnique t)
{
    return t >= ParallaxTechnique::SteepParallax;
}

} // namespace

std::span<const MaterialPreset> materialPresets()
{
    return kPresets;
}

QStringList materialPresetNames()
{
    QStringList names;
    for (const MaterialPreset& p : kPresets) names << QString::fromLatin1(p.name);
    return names;
}

MaterialPane defaultMaterialPane()
{
    MaterialPane p;
    applyDefaults(materialPaneFields(), p);
    return p;
}

std::optional<MaterialViewSettings> applyMaterialPreset(const QString& name,
                                                        const MaterialViewSettings& current)
{
    using T = ParallaxTechnique;
    using S = MaterialShape;
    MaterialViewSettings m = current;
    m.wipe = false;
    if (name == QLatin1String("techniques")) {
        m.panes = {pane(S::Plane, T::NormalMapping, 0.05f), pane(S::Plane, T::ParallaxOffset, 0.05f),
                   pane(S::Plane, T::SteepParallax, 0.05f), pane(S::Plane, T::OcclusionShadowed, 0.05f)};
    } else if (name == QLatin1String("figure7")) {
        m.panes = {pane(S::Plane, T::NormalMapping, 0.06f), pane(S::Plane, T::ParallaxOffset, 0.06f)};
        m.camera.pitch = 30;
    } else if (name == QLatin1String("figure8")) {
        // Too low reads as flat; too high tears the brick tops away from the mortar (the seed's words).
        m.panes = {pane(S::Plane, T::ParallaxOffset, 0.01f), pane(S::Plane, T::ParallaxOffset, 0.25f)};
        m.camera.pitch = 30;
    } else if (name == QLatin1String("shapes")) {
        m.panes = {pane(S::Plane, T::OcclusionShadowed, 0.05f), pane(S::Cube, T::OcclusionShadowed, 0.05f),
                   pane(S::Sphere, T::OcclusionShadowed, 0.05f),
                   pane(S::Cylinder, T::OcclusionShadowed, 0.05f)};
    } else if (name == QLatin1String("wipe")) {
        m.panes = {pane(S::Plane, T::NormalMapping, 0.05f), pane(S::Plane, T::OcclusionShadowed, 0.05f)};
        m.wipe = true;
        m.camera.pitch = 30;
    } else {
        return std::nullopt;
    }
    return m;
}

QString materialPaneLabel(const MaterialPane& p)
{
    QString s = techniqueWords(p.technique);
    if (usesHeight(p.technique)) s += QStringLiteral(", h %1").arg(double(p.heightFactor), 0, 'g', 3);
    if (usesLayers(p.technique)) s += QStringLiteral(", %1-%2 layers").arg(p.minLayers).arg(p.maxLayers);
    return s + QStringLiteral(", ") + p.textureSet;
}

QString matchingMaterialPreset(const MaterialViewSettings& current)
{
    for (const MaterialPreset& preset : kPresets) {
        const QString name = QString::fromLatin1(preset.name);
        const auto applied = applyMaterialPreset(name, current);
        if (applied && applied->panes == current.panes && applied->wipe == current.wipe) return name;
    }
    return QString();
}

QStringList materialPaneLabels(const std::vector<MaterialPane>& panes)
{
    const bool shapesDiffer = std::any_of(panes.begin(), panes.end(),
                                          [&](const MaterialPane& p) { return p.shape != panes.front().shape; });
    const auto& shapeNames = std::find_if(materialPaneFields().begin(), materialPaneFields().end(), [](const auto& f) {
                                 return f.key == "shape";
                             })->enumNames;
    QStringList labels;
    for (const MaterialPane& p : panes)
        labels << (shapesDiffer ? toQString(shapeNames[size_t(p.shape)]) + QStringLiteral(": ") : QString()) +
                      materialPaneLabel(p);
    return labels;
}

} // namespace strata
