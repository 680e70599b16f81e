#include "TriplanarImages.h"

namespace strata::render {

std::array<TextureSlot, 5> textureSlots(const TextureSet& set)
{
    return {TextureSlot{&set.albedo, set.albedoColourSpace, 4},
            TextureSlot{&set.normal, set.normalColourSpace, 3},
            TextureSlot{&set.height, set.heightColourSpace, 1},
            TextureSlot{&set.roughness, set.roughnessColourSpace, 1},
            TextureSlot{&set.ao, set.aoColourSpace, 1}};
}

ProjectionImages loadSetImages(const Project& project, const QString& setName, TextureCache& cache,
                               QStringList& warnings)
{
    ProjectionImages images;
    const TextureSet* set = nullptr;
    for (const TextureSet& s : project.textureSets)
        if (s.name == setName) set = &s;
    if (!set) return images; // the project reader warns about the name, by its key
    const auto maps = textureSlots(*set);
    auto get = [&](const TextureSlot& slot) {
        if (slot.path->isEmpty()) return std::shared_ptr<const TextureImage>();
        QString warning;
        auto image = cache.get(*slot.path, slot.colourSpace, slot.channels, warning);
        // One warning per name: a path in several slots or sets is one image, said once.
        if (!warning.isEmpty() && !warnings.contains(warning)) warnings << warning;
        return image;
    };
    images.albedo = get(maps[0]);
    images.normal = get(maps[1]);
    images.height = get(maps[2]);
    return images;
}

TriplanarImages loadTriplanarImages(const Project& project, TextureCache& cache, QStringList& warnings)
{
    TriplanarImages images;
    const auto slots = triplanarSlots(project.triplanar);
    for (size_t i = 0; i < slots.size(); ++i)
        images[i] = loadSetImages(project, *slots[i].setName, cache, warnings);
    return images;
}

std::vector<ProjectionImages> loadMaterialImages(const Project& project, TextureCache& cache,
                                                 QStringList& warnings)
{
    std::vector<ProjectionImages> images;
    for (const MaterialPane& pane : project.materials.panes)
        images.push_back(loadSetImages(project, pane.textureSet, cache, warnings));
    return images;
}

} // namespace strata::render
