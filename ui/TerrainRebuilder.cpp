#include "TerrainRebuilder.h"

#include <QMetaObject>

namespace strata::ui {

TerrainRebuilder::TerrainRebuilder(QObject* parent)
    : QObject(parent)
{
    qRegisterMetaType<std::shared_ptr<const strata::Mesh>>();
    qRegisterMetaType<strata::TerrainBuildStats>();
    worker_ = std::thread([this] { run(); });
}

TerrainRebuilder::~TerrainRebuilder()
{
    {
        std::lock_guard lock(mutex_);
        quit_ = true;
        pending_.reset();
    }
    wake_.notify_all();
    worker_.join();
}

void TerrainRebuilder::request(const Project& project)
{
    {
        std::lock_guard lock(mutex_);
        pending_ = project;
    }
    wake_.notify_one();
}

bool TerrainRebuilder::busy() const
{
    std::lock_guard lock(mutex_);
    return building_ || pending_.has_value();
}

void TerrainRebuilder::run()
{
    TerrainBuilder builder; // its buffers live as long as the thread
    for (;;) {
        Project project;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [this] { return quit_ || pending_.has_value(); });
            if (quit_) return;
            project = std::move(*pending_);
            pending_.reset();
            building_ = true;
        }
        QMetaObject::invokeMethod(
            this, [this] { Q_EMIT started(); }, Qt::QueuedConnection);
        auto mesh = std::make_shared<Mesh>();
        const TerrainBuildStats stats = builder.build(project, *mesh);
        {
            std::lock_guard lock(mutex_);
            building_ = false;
            if (quit_) return;
        }
        std::shared_ptr<const Mesh> result = std::move(mesh);
        QMetaObject::invokeMethod(
            this, [this, result, stats] { Q_EMIT finished(result, stats); }, Qt::QueuedConnection);
    }
}

} // namespace strata::ui
