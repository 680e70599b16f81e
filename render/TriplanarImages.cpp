#include "TriplanarImages.h"

namespace strata::render {

std::array<TextureSlot, 5> textureSlots(const TextureSet& set)
{
    const QString raw = QStringLiteral("Raw");
    return {TextureSlot{&set.albedo, set.albedoColourSpace, 4}, TextureSlot{&set.normal, raw, 3},
            TextureSlot{&set.height, raw, 1}, TextureSlot{&set.roughness, raw, 1},
            TextureSlot{&set.ao, raw, 1}};
}

TriplanarImages loadTriplanarImages(const Project& project, TextureCache& cache, QStringList& warnings)
{
    TriplanarImages images;
    const auto slots = triplanarSlots(project.triplanar);
    for (size_t i = 0; i < slots.size(); ++i) {
        const TextureSet* set = nullptr;
        for (const TextureSet& s : project.textureSets)
            if (s.name == *slots[i].setName) set = &s;
        if (!set) continue; // the project reader warns about the name, by its key
        const auto maps = textureSlots(*set);
        auto get = [&](const TextureSlot& slot) {
            if (slot.path->isEmpty()) return std::shared_ptr<const TextureImage>();
            QString warning;
            auto image = cache.get(*slot.path, slot.colourSpace, slot.channels, warning);
            if (!warning.isEmpty()) warnings << warning;
            return image;
        };
        images[i].albedo = get(maps[0]);
        images[i].normal = get(maps[1]);
        images[i].height = get(maps[2]);
    }
    return images;
}

} // namespace strata::render
