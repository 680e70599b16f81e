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
    cancel_ = true;
    wake_.notify_all();
    worker_.join();
}

void TerrainRebuilder::request(const Project& project)
{
    {
        std::lock_guard lock(mutex_);
        pending_ = project;
        if (building_) cancel_ = true; // the running build is stale now
    }
    wake_.notify_one();
}

bool TerrainRebuilder::busy() const
{
    std::lock_guard lock(mutex_);
    return building_ || pending_.has_value();
}

void TerrainRebuilder::post(bool complete, std::shared_ptr<const Mesh> mesh, const TerrainBuildStats& stats)
{
    // Queued to the GUI thread; dropped by Qt if this object is gone by then.
    QMetaObject::invokeMethod(
        this,
        [this, complete, mesh, stats] {
            if (complete)
                Q_EMIT finished(mesh, stats);
            else
                Q_EMIT meshReady(mesh, stats);
        },
        Qt::QueuedConnection);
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
            cancel_ = false;
        }
        QMetaObject::invokeMethod(
            this, [this] { Q_EMIT started(); }, Qt::QueuedConnection);
        TerrainBuildStats stats;
        auto mesh = std::make_shared<Mesh>();
        bool whole = builder.buildMesh(project, *mesh, stats, 0, &cancel_);
        if (!stats.error.isEmpty()) {
            {
                std::lock_guard lock(mutex_);
                building_ = false;
                if (quit_) return;
            }
            QMetaObject::invokeMethod(
                this, [this, reason = stats.error] { Q_EMIT refused(reason); }, Qt::QueuedConnection);
            continue;
        }
        if (whole) {
            post(false, std::make_shared<const Mesh>(*mesh), stats); // a copy: AO is written next
            whole = builder.buildOcclusion(project, *mesh, stats, 0, &cancel_);
        }
        {
            std::lock_guard lock(mutex_);
            building_ = false;
            if (quit_) return;
        }
        if (whole) post(true, std::move(mesh), stats);
    }
}

} // namespace strata::ui
