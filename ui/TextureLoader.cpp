#include "TextureLoader.h"

#include <QMetaObject>

namespace strata::ui {

TextureLoader::TextureLoader(std::shared_ptr<render::TextureCache> cache, QObject* parent)
    : QObject(parent)
    , cache_(std::move(cache))
{
    worker_ = std::thread([this] { run(); });
}

TextureLoader::~TextureLoader()
{
    {
        std::lock_guard lock(mutex_);
        quit_ = true;
    }
    wake_.notify_all();
    worker_.join();
}

void TextureLoader::request(const std::vector<TextureSet>& sets)
{
    {
        std::lock_guard lock(mutex_);
        pending_ = sets;
    }
    wake_.notify_one();
}

void TextureLoader::run()
{
    for (;;) {
        std::vector<TextureSet> sets;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [this] { return quit_ || pending_.has_value(); });
            if (quit_) return;
            sets = std::move(*pending_);
            pending_.reset();
        }
        int loaded = 0;
        QStringList warnings;
        for (const TextureSet& set : sets) {
            // Albedo in its declared colour space; every other map is data.
            const std::tuple<const QString*, QString, int> slots[] = {
                {&set.albedo, set.albedoColourSpace, 4},
                {&set.normal, QStringLiteral("Raw"), 3},
                {&set.height, QStringLiteral("Raw"), 1},
                {&set.roughness, QStringLiteral("Raw"), 1},
                {&set.ao, QStringLiteral("Raw"), 1}};
            for (const auto& [path, space, channels] : slots) {
                if (path->isEmpty()) continue;
                QString warning;
                const auto image = cache_->get(*path, space, channels, warning);
                if (image->placeholder)
                    warnings << QStringLiteral("texture set \"%1\": %2").arg(set.name, warning);
                else
                    ++loaded;
            }
            std::lock_guard lock(mutex_);
            if (quit_) return;
        }
        QMetaObject::invokeMethod(
            this, [this, loaded, warnings] { Q_EMIT finished(loaded, warnings); }, Qt::QueuedConnection);
    }
}

} // namespace strata::ui
