#pragma once
// The images of a project's triplanar projections and material panes, through a TextureCache (OpenImageIO).

#include "Project.h"
#include "TerrainTextures.h"
#include "TextureCache.h"

#include <QStringList>

#include <vector>

namespace strata::render {

// How each image of a texture set is read: each in the colour space the set declares for it (the albedo
// sRGB by default, every other map Raw data).
struct TextureSlot {
    const QString* path;
    QString colourSpace;
    int channels;
};
std::array<TextureSlot, 5> textureSlots(const TextureSet& set); // albedo, normal, height, roughness, ao

// Each projection's set by name; a projection whose name the project does not define (loadProject warns
// about it) is drawn with neutral stand-ins. Missing files give the cache's placeholder and its warning.
TriplanarImages loadTriplanarImages(const Project& project, TextureCache& cache, QStringList& warnings);
// The albedo, normal and height images of the texture set named `setName` (none when no set has it).
ProjectionImages loadSetImages(const Project& project, const QString& setName, TextureCache& cache,
                               QStringList& warnings);
// Each material pane's set, in pane order.
std::vector<ProjectionImages> loadMaterialImages(const Project& project, TextureCache& cache,
                                                 QStringList& warnings);

} // namespace strata::render
