#pragma once
// The project: the single model of all editable state. Plain data; reading, validating and writing it
// is ProjectFile's job, the meaning of each field is ParamTable's.

#include "DensitySettings.h"
#include "ProjectSettings.h"

#include <QJsonObject>
#include <QString>

namespace strata {

struct Project {
    DensitySettings density;
    GridSettings grid;
    MeshSettings mesh;
    AoSettings ao;
    MaterialSettings material;
    std::vector<TextureSet> textureSets;
    TriplanarSettings triplanar;
    CameraSettings camera;
    ViewSettings view;
    MaterialViewSettings materials;
    LightSettings light;
    ColourSettings colour;

    // The document as read, so that keys this version does not know survive a save.
    QJsonObject unknownKeys;

    bool operator==(const Project& other) const = default;

    // The parameters' defaults (ParamTable) with the cascades preset's pillars and octaves.
    static Project defaults();
};

} // namespace strata
