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
    const std::pair<const char*, const QString*> projections[4] = {
        {"triplanar.x", &project.triplanar.x},
        {"triplanar.yTop", &project.triplanar.yTop},
        {"triplanar.yBottom", &project.triplanar.yBottom},
        {"triplanar.z", &project.triplanar.z}};
    for (size_t i = 0; i < 4; ++i) {
        const auto [key, name] = projections[i];
        const TextureSet* set = nullptr;
        for (const TextureSet& s : project.textureSets)
            if (s.name == *name) set = &s;
        if (!set) {
            if (!project.textureSets.empty() || !name->isEmpty())
                warnings << QStringLiteral("%1: no texture set named \"%2\"").arg(QLatin1String(key), *name);
            continue;
        }
        const auto slots = textureSlots(*set);
        auto get = [&](const TextureSlot& slot) {
            if (slot.path->isEmpty()) return std::shared_ptr<const TextureImage>();
            QString warning;
            auto image = cache.get(*slot.path, slot.colourSpace, slot.channels, warning);
            if (!warning.isEmpty()) warnings << warning;
            return image;
        };
        images[i].albedo = get(slots[0]);
        images[i].normal = get(slots[1]);
        images[i].height = get(slots[2]);
    }
    return images;
}

} // namespace strata::render
