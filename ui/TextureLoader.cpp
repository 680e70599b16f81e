#include "TextureLoader.h"

#include "TriplanarImages.h"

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
    cancel_ = true;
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
        std::vector<std::pair<QString, QString>> used;
        for (const TextureSet& set : sets)
            for (const auto& [path, space, channels] : render::textureSlots(set))
                if (!path->isEmpty()) used.emplace_back(*path, space);
        cache_->retainOnly(used);
        int loaded = 0;
        QStringList warnings;
        for (const TextureSet& set : sets) {
            for (const auto& [path, space, channels] : render::textureSlots(set)) {
                if (cancel_) return;
                if (path->isEmpty()) continue;
                QString warning;
                const auto image = cache_->get(*path, space, channels, warning, &cancel_);
                if (cancel_) return;
                if (image->placeholder)
                    warnings << QStringLiteral("texture set \"%1\": %2, shown as a checker")
                                    .arg(set.name, warning);
                else
                    ++loaded;
                if (!image->placeholder && !warning.isEmpty())
                    warnings << QStringLiteral("texture set \"%1\": %2").arg(set.name, warning);
            }
        }
        QMetaObject::invokeMethod(
            this, [this, loaded, warnings] { Q_EMIT finished(loaded, warnings); }, Qt::QueuedConnection);
    }
}

} // namespace strata::ui
